#include "api/obj_polylines.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "api/errors.h"
#include "core/errors.h"
#include "core/quad/find_cycles.h"

namespace sketchlift::api {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string network_path(const std::string& name) {
  return std::string(SKETCHLIFT_SHARED_DATA) + "/networks/" + name;
}

std::string pointer_of_error(const std::string& text, const Limits& limits = {}) {
  try {
    read_obj_polylines(text, limits);
  } catch (const Error& e) {
    return std::string(e.kind()) + " " + (e.where().empty() ? "" : e.where()[0].pointer);
  }
  return "no error";
}

TEST(ObjPolylines, ChainsTwoPointSegmentsBetweenJunctions) {
  // A "T": 1-2-3 and 2-4, written as 2-point segments, plus a separate closed triangle.
  const auto r = read_obj_polylines(
      "# comment\nv 0 0 0\nv 1 0 0\nv 2 0 0\nv 1 1 0\n"
      "l 1 2\nl 2 3\nl 2 4\n"
      "v 5 0 0\nv 6 0 0\nv 5 1 0\nl -3 -2\nl 6 7\nl 7 5\nvn 0 0 1\ng grp\n",
      {});
  EXPECT_EQ(r.points.size(), 7u);
  EXPECT_EQ(r.segments.size(), 6u);
  EXPECT_EQ(r.junctions, 1);
  EXPECT_EQ(r.open_ends, 3);
  ASSERT_EQ(r.chains.size(), 4u);  // three spokes of the T, one closed triangle
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.chains[i].size(), 2u);
  ASSERT_EQ(r.chains[3].size(), 4u);
  EXPECT_EQ(r.chains[3].front(), r.chains[3].back());
}

TEST(ObjPolylines, LongLRecordIsOnePolyline) {
  const auto r = read_obj_polylines("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nl 1 2 3 4\nl 2 1\n", {});
  EXPECT_EQ(r.segments.size(), 3u);  // 2-1 duplicates 1-2
  ASSERT_EQ(r.chains.size(), 1u);
  EXPECT_EQ(r.chains[0].size(), 4u);
  EXPECT_EQ(r.chains[0][3], Vec3(3, 0, 0));
}

TEST(ObjPolylines, TrailingCommentsEndEveryRecord) {
  const auto r = read_obj_polylines(
      "v 0 0 0 # origin\nv 1 0 0#x\nv 2 0 0\nl 1 2 3 # the axis\nl 3 2#again\n# l 1 3\n", {});
  EXPECT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.segments.size(), 2u);
  ASSERT_EQ(r.chains.size(), 1u);
  EXPECT_EQ(r.chains[0].size(), 3u);
  EXPECT_EQ(pointer_of_error("v 0 0 0\nv 1 0 0\nl 1 # 2\n"), "parse-error /line/3");
}

TEST(ObjPolylines, ErrorsNameTheLine) {
  EXPECT_EQ(pointer_of_error("v 0 0 0\nv 1 x 0\n"), "parse-error /line/2");
  EXPECT_EQ(pointer_of_error("v 0 0\n"), "parse-error /line/1");
  EXPECT_EQ(pointer_of_error("v 0 0 0\nv 1 0 0\n\nl 1 3\n"), "parse-error /line/4");
  EXPECT_EQ(pointer_of_error("v 0 0 0\nl 1 0\n"), "parse-error /line/2");
  EXPECT_EQ(pointer_of_error("v 0 0 0\nl -2 1\n"), "parse-error /line/2");
  EXPECT_EQ(pointer_of_error("v 0 0 0\nl 1\n"), "parse-error /line/2");
  EXPECT_EQ(pointer_of_error("v 0 0 1e999\n"), "invalid-input /line/1");
  EXPECT_EQ(pointer_of_error("v 0 0 nan\n"), "invalid-input /line/1");
  EXPECT_EQ(pointer_of_error("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"), "invalid-input /line/4");
  Limits two;
  two.max_points = 2;
  EXPECT_EQ(pointer_of_error("v 0 0 0\nv 1 0 0\nv 2 0 0\n", two), "too-large /line/3");
}

TEST(ObjPolylines, WritesQuadMeshesOneBased) {
  PolyMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.1234567891234}};
  m.faces = {{0, 1, 2, 3}};
  EXPECT_EQ(write_obj_mesh(m),
            "# sketchlift quad mesh\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.123456789\nf 1 2 3 4\n");
}

/// README table of ../shared/data/networks: points, segments, junctions, open ends.
struct NetworkRow {
  const char* file;
  std::size_t points, segments;
  int junctions, open_ends;
};

class SharedNetworks : public ::testing::TestWithParam<NetworkRow> {};

TEST_P(SharedNetworks, CountsMatchTheReadme) {
  const NetworkRow row = GetParam();
  const auto r = read_obj_polylines(read_file(network_path(row.file)), {});
  EXPECT_EQ(r.points.size(), row.points);
  EXPECT_EQ(r.segments.size(), row.segments);
  EXPECT_EQ(r.junctions, row.junctions);
  EXPECT_EQ(r.open_ends, row.open_ends);
  // Every segment lies in exactly one chain; chain ends are junctions or open ends, so
  // sum over chains of (points - 1) == segments.
  std::size_t chained = 0;
  for (const auto& c : r.chains) chained += c.size() - 1;
  EXPECT_EQ(chained, row.segments);
}

INSTANTIATE_TEST_SUITE_P(
    Readme, SharedNetworks,
    ::testing::Values(NetworkRow{"box.obj", 2906, 2910, 5, 0},
                      NetworkRow{"torus.obj", 2514, 2516, 2, 0},
                      NetworkRow{"spherecylinder.obj", 1803, 1806, 3, 0},
                      NetworkRow{"ellipsetorus.obj", 3373, 3375, 2, 0},
                      NetworkRow{"dress.obj", 1338, 1339, 1, 0},
                      NetworkRow{"sewing_machine.obj", 3876, 3880, 8, 0},
                      NetworkRow{"expresso_teaser_spoon.obj", 1945, 1968, 34, 0},
                      NetworkRow{"car.obj", 3248, 3245, 25, 43},
                      NetworkRow{"boat.obj", 3072, 3053, 8, 47},
                      NetworkRow{"bathtub.obj", 5059, 5058, 5, 10},
                      NetworkRow{"iron.obj", 3111, 3112, 2, 2},
                      NetworkRow{"spaceship.obj", 3355, 3289, 7, 142}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

quad::CycleSearch cycles_of(const std::string& file) {
  const auto r = read_obj_polylines(read_file(network_path(file)), {});
  quad::CurveNetwork net;
  for (std::size_t i = 0; i < r.chains.size(); ++i) net.curves.push_back({std::to_string(i), r.chains[i]});
  return quad::find_cycles(net, {}, Deadline::never());
}

/// V - E + F of the cycle graph (nodes = distinct curve ends).
int euler_characteristic(const quad::CurveNetwork& net) {
  std::vector<Vec3> nodes;
  auto add = [&](const Vec3& p) {
    for (const Vec3& q : nodes)
      if (q == p) return;
    nodes.push_back(p);
  };
  for (const auto& c : net.curves) {
    add(c.points.front());
    add(c.points.back());
  }
  return static_cast<int>(nodes.size()) - static_cast<int>(net.curves.size()) +
         static_cast<int>(net.cycles.size());
}

TEST(FindCyclesOnSharedData, BoxIsAClosedGenusZeroLayout) {
  // box.obj: 12 strokes in 4 components that cross without shared points; once the
  // crossings are junctions the strokes cut the box into 30 faces (measured), forming a
  // closed surface: every curve bounds exactly two cycles and V - E + F = 2.
  const auto r = cycles_of("box.obj");
  EXPECT_EQ(r.network.cycles.size(), 30u);
  EXPECT_EQ(euler_characteristic(r.network), 2);
  std::vector<int> uses(r.network.curves.size(), 0);
  for (const auto& c : r.network.cycles)
    for (const auto& ref : c) ++uses[ref.curve];
  for (int u : uses) EXPECT_EQ(u, 2);
  EXPECT_EQ(r.dropped_dangling, 0);
}

TEST(FindCyclesOnSharedData, TorusIsAFourByFourGridOfQuads) {
  const auto r = cycles_of("torus.obj");
  ASSERT_EQ(r.network.cycles.size(), 16u);
  for (const auto& c : r.network.cycles) EXPECT_EQ(c.size(), 4u);
  EXPECT_EQ(euler_characteristic(r.network), 0);  // a torus
}

TEST(FindCyclesOnSharedData, SpaceshipDropsDanglingStrokes) {
  const auto r = cycles_of("spaceship.obj");
  EXPECT_GT(r.dropped_dangling, 0);
  EXPECT_GT(r.network.cycles.size(), 0u);
  for (const auto& c : r.network.curves) EXPECT_GE(c.points.size(), 2u);
}

}  // namespace
}  // namespace sketchlift::api
