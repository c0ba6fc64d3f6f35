// api/multipart.h — multipart/form-data bodies (RFC 7578): named parts as byte views.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sketchlift::api {

struct MultipartPart {
  std::string name;          ///< Content-Disposition name
  std::string content_type;  ///< the part's Content-Type, empty when absent
  std::string_view body;     ///< view into the request body
};

/// The boundary parameter of a multipart/form-data Content-Type, or "" when absent.
std::string multipart_boundary(std::string_view content_type);

/// Splits `body` at `boundary`. Malformed framing (no opening or closing delimiter, a part
/// without headers or a name) -> ParseError at "" naming the part. O(body).
std::vector<MultipartPart> parse_multipart(std::string_view body, std::string_view boundary);

}  // namespace sketchlift::api
