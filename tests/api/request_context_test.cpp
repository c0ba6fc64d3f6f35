#include "api/request_context.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace sketchlift::api {

TEST(NegotiateFormat, QueryParameterWins) {
  EXPECT_EQ(negotiate_format("obj", "model/gltf-binary"), OutputFormat::obj);
  EXPECT_EQ(negotiate_format("glb", ""), OutputFormat::glb);
  EXPECT_EQ(negotiate_format("gltf", ""), OutputFormat::gltf);
}

TEST(NegotiateFormat, AcceptHeaderWhenNoParameter) {
  EXPECT_EQ(negotiate_format(std::nullopt, "model/gltf-binary"), OutputFormat::glb);
  EXPECT_EQ(negotiate_format(std::nullopt, "model/obj, application/json"), OutputFormat::obj);
  EXPECT_EQ(negotiate_format(std::nullopt, "application/json, model/obj"), OutputFormat::json);
  EXPECT_EQ(negotiate_format(std::nullopt, "*/*"), OutputFormat::json);
  EXPECT_EQ(negotiate_format(std::nullopt, ""), OutputFormat::json);
}

TEST(NegotiateFormat, UnknownParameterIsInvalidInputAtFormat) {
  try {
    negotiate_format("fbx", "");
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/format");
  }
}

}  // namespace sketchlift::api
