#include "api/mesh_json.h"

#include <gtest/gtest.h>

namespace sketchlift::api {
namespace {

TEST(MeshJson, ShortDeterministicNumbers) {
  EXPECT_EQ(format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(short_number(123456789.123), 123456789.0);
}

TEST(MeshJson, VerticesThenFaces) {
  PolyMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1.0 / 3.0, -0.0}};
  m.faces = {{0, 1, 2, 3}};
  m.faces.push_back({3, 2, 1});
  std::string text = "prefix ";
  append_mesh_json(text, m);
  EXPECT_EQ(text,
            R"(prefix {"vertices":[[0,0,0],[1,0,0],[1,1,0],[0,0.333333333,0]],"faces":[[0,1,2,3],[3,2,1]]})");
}

TEST(MeshJson, EmptyMeshIsValidJson) {
  std::string text;
  append_mesh_json(text, PolyMesh{});
  EXPECT_EQ(text, R"({"vertices":[],"faces":[]})");
}

}  // namespace
}  // namespace sketchlift::api
