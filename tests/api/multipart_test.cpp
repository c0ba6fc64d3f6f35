// tests/api/multipart_test.cpp — multipart/form-data framing and base64 decoding.
#include "api/multipart.h"

#include <gtest/gtest.h>

#include "api/base64_decode.h"
#include "api/errors.h"
#include "api/gltf_writer.h"

namespace sketchlift::api {
namespace {

TEST(Multipart, PartsKeepTheirBytesExactly) {
  const std::string binary("\x00\x01\r\n--not-a-boundary\xff", 22);
  const std::string body = "preamble\r\n--XX\r\nContent-Disposition: form-data; name=\"rig\"; "
                           "filename=\"a.glb\"\r\nContent-Type: model/gltf-binary\r\n\r\n" +
                           binary + "\r\n--XX\r\nContent-Disposition: form-data; name=drawing\r\n\r\n"
                           "<svg/>\r\n--XX--\r\n";
  EXPECT_EQ(multipart_boundary("multipart/form-data; boundary=XX"), "XX");
  EXPECT_EQ(multipart_boundary("multipart/form-data; boundary=\"XX\"; charset=utf-8"), "XX");
  const auto parts = parse_multipart(body, "XX");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "rig");
  EXPECT_EQ(parts[0].content_type, "model/gltf-binary");
  EXPECT_EQ(std::string(parts[0].body), binary);
  EXPECT_EQ(parts[1].name, "drawing");
  EXPECT_EQ(std::string(parts[1].body), "<svg/>");
}

TEST(Multipart, BrokenFramingIsAParseError) {
  EXPECT_THROW(parse_multipart("no boundary here", "XX"), ParseError);
  EXPECT_THROW(parse_multipart("--XX\r\nContent-Disposition: form-data; name=\"a\"\r\n\r\nunclosed", "XX"),
               ParseError);
  EXPECT_THROW(parse_multipart("--XX\r\nX-Other: 1\r\n\r\nbody\r\n--XX--", "XX"), ParseError);
  EXPECT_THROW(parse_multipart("--XX--", ""), ParseError);
}

TEST(Base64, DecodesWhatTheWriterEncodes) {
  for (const std::string s : {std::string(""), std::string("a"), std::string("ab"),
                              std::string("abc"), std::string("\x00\xff\x10\x80 glTF", 10)})
    EXPECT_EQ(base64_decode(base64_encode(s), "/x"), s);
  EXPECT_EQ(base64_decode("Z2xU\nRg==", "/x"), "glTF");
  EXPECT_THROW(base64_decode("ab$c", "/x"), InvalidInput);
  EXPECT_THROW(base64_decode("abcde", "/x"), InvalidInput);
  EXPECT_THROW(base64_decode("ab=c", "/x"), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::api
