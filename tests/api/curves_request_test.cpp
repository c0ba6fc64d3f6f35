#include "api/curves_request.h"

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

const char* kSquare = R"({
  "curves": [
    {"id": "bottom", "points": [[0,0,0],[1,0,0]]},
    {"id": "right",  "points": [[1,0,0],[1,1,0]]},
    {"id": "top",    "points": [[0,1,0],[1,1,0]]},
    {"id": "left",   "points": [[0,1,0],[0,0,0]]}
  ],
  "cycles": [["bottom", "right", "-top", "left"]],
  "options": {"edge_length": 0.1, "max_seconds": 5, "seed": 42}
})";

/// The pointer of the first problem of an Error (the test fails if there is none).
template <class E>
std::string pointer_of(const std::string& body, const Limits& limits = {}) {
  try {
    parse_curves_request(body, limits);
  } catch (const E& e) {
    if (e.where().empty()) return "<no pointer>";
    return e.where()[0].pointer;
  } catch (const std::exception& e) {
    return std::string("<other exception: ") + e.what() + ">";
  }
  return "<no exception>";
}

TEST(CurvesRequest, ParsesTheApiExample) {
  const auto r = parse_curves_request(kSquare, {});
  ASSERT_EQ(r.network.curves.size(), 4u);
  EXPECT_EQ(r.network.curves[2].id, "top");
  EXPECT_EQ(r.network.curves[2].points[1], Vec3(1, 1, 0));
  ASSERT_EQ(r.network.cycles.size(), 1u);
  ASSERT_EQ(r.network.cycles[0].size(), 4u);
  EXPECT_EQ(r.network.cycles[0][2].curve, 2);
  EXPECT_TRUE(r.network.cycles[0][2].reversed);
  EXPECT_FALSE(r.network.cycles[0][1].reversed);
  EXPECT_DOUBLE_EQ(r.options.edge_length, 0.1);
  EXPECT_EQ(r.max_seconds, 5.0);
  EXPECT_EQ(r.seed, 42);
}

TEST(CurvesRequest, DefaultIdIsTheIndexAndOptionsAreOptional) {
  const auto r = parse_curves_request(R"({"curves":[{"points":[[0,0,0],[1,0,0]]},
                                                    {"points":[[1,0,0],[0,0,0]]}]})", {});
  EXPECT_EQ(r.network.curves[0].id, "0");
  EXPECT_EQ(r.network.curves[1].id, "1");
  EXPECT_TRUE(r.network.cycles.empty());
  EXPECT_EQ(r.options.edge_length, 0);
  EXPECT_FALSE(r.max_seconds);
  EXPECT_FALSE(r.seed);
}

TEST(CurvesRequest, MalformedJsonIsParseErrorWithBytePosition) {
  try {
    parse_curves_request(R"({"curves": [)", {});
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("byte offset 12"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_curves_request("", {}), ParseError);
  EXPECT_THROW(parse_curves_request(R"({"curves": [{"points": [[NaN,0,0],[1,0,0]]}]})", {}),
               ParseError);
}

TEST(CurvesRequest, NumberOverflowIsInvalidInputAtItsPointer) {
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,1e999,0]]}]})"),
            "/curves/0/points/1/1");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
                                       "options": {"edge_length": -1e400}})"),
            "/options/edge_length");
}

TEST(CurvesRequest, WrongTypesNameTheirField) {
  EXPECT_EQ(pointer_of<InvalidInput>("[1,2]"), "");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": {}})"), "/curves");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [3]})"), "/curves/0");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"id": 7, "points": [[0,0,0],[1,0,0]]}]})"),
            "/curves/0/id");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": "abc"}]})"), "/curves/0/points");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0]]}]})"),
            "/curves/0/points/1");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,"0",0]]}]})"),
            "/curves/0/points/1/1");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}], "cycles": {}})"),
            "/cycles");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}], "cycles": [[0]]})"),
            "/cycles/0/0");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}], "options": []})"),
            "/options");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
                                       "options": {"max_seconds": "10"}})"),
            "/options/max_seconds");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
                                       "options": {"seed": 1.5}})"),
            "/options/seed");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
                                       "options": {"edge_length": 0}})"),
            "/options/edge_length");
}

TEST(CurvesRequest, UnknownKeysAreRejected) {
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
                                       "options": {"edge_lenght": 0.1}})"),
            "/options/edge_lenght");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}], "cycle": []})"),
            "/cycle");
}

TEST(CurvesRequest, EmptyAndShortThingsAreInvalid) {
  EXPECT_EQ(pointer_of<InvalidInput>(R"({})"), "/curves");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": []})"), "/curves");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0]]}]})"), "/curves/0/points");
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}], "cycles": [[]]})"),
            "/cycles/0");
}

TEST(CurvesRequest, UnknownCurveIdInACycle) {
  const std::string body = R"({"curves": [{"id": "a", "points": [[0,0,0],[1,0,0]]},
                                          {"id": "b", "points": [[1,0,0],[0,0,0]]}],
                              "cycles": [["a", "b"], ["a", "-b"], ["a", "c9"]]})";
  try {
    parse_curves_request(body, {});
    FAIL();
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/cycles/2/1");
    EXPECT_EQ(e.where()[0].message, "unknown curve id \"c9\"");
    EXPECT_STREQ(e.what(), "cycle 2 names curve \"c9\", which is not in curves");
  }
}

TEST(CurvesRequest, DuplicateIdsAndSeveralProblemsAreCollected) {
  try {
    parse_curves_request(R"({"curves": [{"id": "a", "points": [[0,0,0],[1,0,0]]},
                                        {"id": "a", "points": [[1,0,0],[0,0,0]]},
                                        {"points": [[0,0,0]]}]})",
                         {});
    FAIL();
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 2u);
    EXPECT_EQ(e.where()[0].pointer, "/curves/1/id");
    EXPECT_EQ(e.where()[0].message, "duplicate curve id \"a\"");
    EXPECT_EQ(e.where()[1].pointer, "/curves/2/points");
  }
  // A reversed-looking id would be ambiguous in cycles.
  EXPECT_EQ(pointer_of<InvalidInput>(R"({"curves": [{"id": "-a", "points": [[0,0,0],[1,0,0]]}]})"),
            "/curves/0/id");
}

TEST(CurvesRequest, CountsOverTheLimitsAreTooLarge) {
  Limits small;
  small.max_points = 1000;
  std::string many = R"({"curves": [{"points": [)";
  for (int i = 0; i < 1'000'000; ++i) many += (i ? ",[" : "[") + std::to_string(i) + ",0,0]";
  many += "]}]}";
  EXPECT_EQ(pointer_of<TooLarge>(many, small), "/curves");
  Limits two_curves;
  two_curves.max_curves = 2;
  EXPECT_EQ(pointer_of<TooLarge>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]},
      {"points": [[0,0,0],[1,0,0]]}, {"points": [[0,0,0],[1,0,0]]}]})", two_curves), "/curves");
  Limits one_cycle;
  one_cycle.max_cycles = 1;
  EXPECT_EQ(pointer_of<TooLarge>(R"({"curves": [{"points": [[0,0,0],[1,0,0]]}],
      "cycles": [["0"], ["0"]]})", one_cycle), "/cycles");
}

TEST(CurvesRequest, ContentTypes) {
  EXPECT_EQ(curves_body_kind("application/json"), CurvesBodyKind::json);
  EXPECT_EQ(curves_body_kind("Application/JSON; charset=utf-8"), CurvesBodyKind::json);
  EXPECT_EQ(curves_body_kind("application/vnd.sketchlift+json"), CurvesBodyKind::json);
  EXPECT_EQ(curves_body_kind(""), CurvesBodyKind::json);
  EXPECT_EQ(curves_body_kind("model/obj"), CurvesBodyKind::obj);
  EXPECT_THROW(curves_body_kind("text/plain"), UnsupportedMediaType);
  EXPECT_THROW(curves_body_kind("application/xml"), UnsupportedMediaType);
  EXPECT_THROW(curves_body_kind("multipart/form-data; boundary=x"), UnsupportedMediaType);
}

TEST(CurvesRequest, ObjBodyBecomesCurvesNamedByIndex) {
  const auto r = parse_curves_body("v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n", "model/obj", {});
  ASSERT_EQ(r.network.curves.size(), 1u);
  EXPECT_EQ(r.network.curves[0].id, "0");
  EXPECT_EQ(r.network.curves[0].points.size(), 3u);
  EXPECT_THROW(parse_curves_body("v 0 0 0\n", "model/obj", {}), InvalidInput);
}

/// Three cycles over curves a/b (two curves each, only their count matters here) plus `holes`.
std::string with_holes(const std::string& holes, bool cycles = true) {
  return std::string(R"({"curves": [{"id": "a", "points": [[0,0,0],[1,0,0]]},
                                    {"id": "b", "points": [[1,0,0],[0,0,0]]}],)") +
         (cycles ? R"("cycles": [["a", "b"], ["a", "b"], ["a", "b"]],)" : "") + R"("holes": )" + holes + "}";
}

TEST(CurvesRequest, HolesAreParsed) {
  const auto r = parse_curves_request(with_holes("[[0, 1], [0, 2]]"), {});
  ASSERT_EQ(r.network.holes.size(), 2u);
  EXPECT_EQ(r.network.holes[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(r.network.holes[1], (std::array<int, 2>{0, 2}));
  EXPECT_TRUE(parse_curves_request(with_holes("[]"), {}).network.holes.empty());
  EXPECT_TRUE(parse_curves_request(kSquare, {}).network.holes.empty());
}

TEST(CurvesRequest, BadHolesNameTheirPointer) {
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("{}")), "/holes");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 1]]", false)), "/holes");  // needs cycles
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0]]")), "/holes/0");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[3]")), "/holes/0");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 1, 2]]")), "/holes/0");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 3]]")), "/holes/0/1");   // unknown cycle
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[-1, 1]]")), "/holes/0/0");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 1.5]]")), "/holes/0/1");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, \"1\"]]")), "/holes/0/1");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 18446744073709551615]]")), "/holes/0/1");
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[1, 1]]")), "/holes/0/1");   // its own hole
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 1], [2, 1]]")), "/holes/1/1");  // a hole twice
  EXPECT_EQ(pointer_of<InvalidInput>(with_holes("[[0, 1], [1, 2]]")), "/holes/1/0");  // a hole as outer
  try {
    parse_curves_request(with_holes("[[0, 1], [0, 1]]"), {});
    FAIL();
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].message, "cycle 1 is already a hole (holes/0)");
  }
}

}  // namespace
}  // namespace sketchlift::api
