#include "api/strokes_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;

/// The pointer of the single problem `fn` raises as E; "NO ERROR" / "WRONG TYPE" otherwise.
template <class E, class Fn>
std::string pointer_of(Fn&& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.where().empty() ? "NO POINTER" : e.where()[0].pointer;
  } catch (const std::exception& e) {
    return std::string("WRONG TYPE: ") + e.what();
  }
  return "NO ERROR";
}

TEST(StrokesJson, ReadsStrokesInOrder) {
  const Drawing d = read_strokes_json(json::parse(R"({"strokes": [[[0, 0], [10.5, -2]], [[1, 1], [2, 2], [3, 1e3]]]})"), {});
  ASSERT_EQ(d.strokes.size(), 2u);
  ASSERT_EQ(d.closed.size(), 2u);
  EXPECT_EQ(d.strokes[0], (Polyline2{{0, 0}, {10.5, -2}}));
  EXPECT_EQ(d.strokes[1], (Polyline2{{1, 1}, {2, 2}, {3, 1000}}));
  EXPECT_FALSE(d.closed[0]);
  EXPECT_FALSE(d.closed[1]);
  EXPECT_EQ(point_count(d), 5u);
  EXPECT_EQ(d.viewport.width, 0);
}

TEST(StrokesJson, CoincidentEndsCloseAndDuplicatesMerge) {
  const Drawing d = read_strokes_json(
      json::parse(R"({"strokes": [[[0,0],[4,0],[4,0],[4,3],[0,0]], [[0,0],[1,0],[0,0]], [[5,5],[5,5],[6,5]]]})"), {});
  ASSERT_EQ(d.strokes.size(), 3u);
  EXPECT_EQ(d.strokes[0], (Polyline2{{0, 0}, {4, 0}, {4, 3}}));
  EXPECT_TRUE(d.closed[0]);
  EXPECT_EQ(d.strokes[1], (Polyline2{{0, 0}, {1, 0}}));
  EXPECT_TRUE(d.closed[1]);
  EXPECT_EQ(d.strokes[2], (Polyline2{{5, 5}, {6, 5}}));
  EXPECT_FALSE(d.closed[2]);
}

TEST(StrokesJson, WrongTypesAndShapesAreInvalidInputAtTheirPointer) {
  auto at = [](const char* text) {
    return pointer_of<InvalidInput>([&] { read_strokes_json(json::parse(text), {}, "/drawing"); });
  };
  EXPECT_EQ(at(R"([1, 2])"), "/drawing");
  EXPECT_EQ(at(R"({})"), "/drawing/strokes");
  EXPECT_EQ(at(R"({"strokes": {}})"), "/drawing/strokes");
  EXPECT_EQ(at(R"({"strokes": []})"), "/drawing/strokes");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[1,1]], "x"]})"), "/drawing/strokes/1");
  EXPECT_EQ(at(R"({"strokes": [[]]})"), "/drawing/strokes/0");
  EXPECT_EQ(at(R"({"strokes": [[[0,0]]]})"), "/drawing/strokes/0");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[0,0]]]})"), "/drawing/strokes/0");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[1,1,1]]]})"), "/drawing/strokes/0/1");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[1]]]})"), "/drawing/strokes/0/1");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],{"x":1,"y":1}]]})"), "/drawing/strokes/0/1");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[1,1]],[[0,0],[1,"2"]]]})"), "/drawing/strokes/1/1/1");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[true,1]]]})"), "/drawing/strokes/0/1/0");
  EXPECT_EQ(at(R"({"strokes": [[[0,0],[null,1]]]})"), "/drawing/strokes/0/1/0");
  // The default pointer prefix.
  EXPECT_EQ(pointer_of<InvalidInput>([] { read_strokes_json(json::parse(R"({"strokes": 1})"), {}); }),
            "/drawing/strokes");
}

TEST(StrokesJson, NonFiniteCoordinatesAreInvalidInput) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    json j = {{"strokes", json::array({json::array({json::array({0.0, 0.0}), json::array({1.0, bad})})})}};
    EXPECT_EQ(pointer_of<InvalidInput>([&] { read_strokes_json(j, {}); }), "/drawing/strokes/0/1/1");
  }
  // An overflowing product that a caller may have computed.
  json big = json::parse(R"({"strokes": [[[0,0],[1e308,1]]]})");
  big["strokes"][0][1][0] = big["strokes"][0][1][0].get<double>() * 10;
  EXPECT_EQ(pointer_of<InvalidInput>([&] { read_strokes_json(big, {}); }), "/drawing/strokes/0/1/0");
}

TEST(StrokesJson, CountsOverTheLimitsAreTooLarge) {
  Limits limits;
  limits.max_strokes = 2;
  limits.max_points = 5;
  const json three = json::parse(R"({"strokes": [[[0,0],[1,1]], [[0,0],[1,1]], [[0,0],[1,1]]]})");
  EXPECT_EQ(pointer_of<TooLarge>([&] { read_strokes_json(three, limits); }), "/drawing/strokes");
  const json six = json::parse(R"({"strokes": [[[0,0],[1,1],[2,2]], [[0,0],[1,1],[2,2]]]})");
  EXPECT_EQ(pointer_of<TooLarge>([&] { read_strokes_json(six, limits); }), "/drawing/strokes");
  // Limits are checked before the points are: a bad point in an oversized body is still 413.
  const json bad = json::parse(R"({"strokes": [[[0,0],[1,1],[2,2]], [[0,0],[1,1],["x",2]]]})");
  EXPECT_EQ(pointer_of<TooLarge>([&] { read_strokes_json(bad, limits); }), "/drawing/strokes");
  const json five = json::parse(R"({"strokes": [[[0,0],[1,1],[2,2]], [[0,0],[1,1]]]})");
  EXPECT_EQ(read_strokes_json(five, limits).strokes.size(), 2u);
}

}  // namespace
}  // namespace sketchlift::api
