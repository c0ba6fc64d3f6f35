#include "api/multipart.h"

#include <algorithm>
#include <cctype>

#include "api/errors.h"

namespace sketchlift::api {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

/// The value of parameter `key` in a header value like `form-data; name="rig"`.
std::string parameter(std::string_view header, std::string_view key) {
  const std::string h = lower(header);
  std::size_t at = 0;
  while ((at = h.find(key, at)) != std::string::npos) {
    const bool start = at == 0 || h[at - 1] == ';' || h[at - 1] == ' ';
    const std::size_t eq = at + key.size();
    if (start && eq < h.size() && h[eq] == '=') {
      std::string_view v = header.substr(eq + 1);
      if (!v.empty() && v.front() == '"') {
        v.remove_prefix(1);
        return std::string(v.substr(0, v.find('"')));
      }
      return std::string(trim(v.substr(0, v.find(';'))));
    }
    at = eq;
  }
  return "";
}

}  // namespace

std::string multipart_boundary(std::string_view content_type) {
  return parameter(content_type, "boundary");
}

std::vector<MultipartPart> parse_multipart(std::string_view body, std::string_view boundary) {
  if (boundary.empty()) throw ParseError("", "multipart/form-data without a boundary parameter");
  const std::string delimiter = "--" + std::string(boundary);
  std::size_t at = body.find(delimiter);
  if (at == std::string_view::npos) throw ParseError("", "multipart body without its opening boundary");
  std::vector<MultipartPart> parts;
  while (true) {
    at += delimiter.size();
    if (body.substr(at, 2) == "--") return parts;  // closing delimiter
    if (body.substr(at, 2) == "\r\n") at += 2;
    else if (body.substr(at, 1) == "\n") at += 1;
    const std::size_t next = body.find(delimiter, at);
    if (next == std::string_view::npos)
      throw ParseError("", "multipart part " + std::to_string(parts.size()) + " is not closed by a boundary");
    std::string_view part = body.substr(at, next - at);
    // The CRLF before the delimiter belongs to the delimiter.
    if (part.size() >= 2 && part.substr(part.size() - 2) == "\r\n") part.remove_suffix(2);
    else if (!part.empty() && part.back() == '\n') part.remove_suffix(1);
    std::size_t header_end = part.find("\r\n\r\n");
    std::size_t skip = 4;
    if (header_end == std::string_view::npos) { header_end = part.find("\n\n"); skip = 2; }
    if (header_end == std::string_view::npos)
      throw ParseError("", "multipart part " + std::to_string(parts.size()) + " has no header block");
    MultipartPart p;
    std::string_view headers = part.substr(0, header_end);
    while (!headers.empty()) {
      const std::size_t eol = headers.find('\n');
      const std::string_view line = trim(headers.substr(0, eol));
      headers = eol == std::string_view::npos ? std::string_view() : headers.substr(eol + 1);
      const std::size_t colon = line.find(':');
      if (colon == std::string_view::npos) continue;
      const std::string name = lower(trim(line.substr(0, colon)));
      const std::string_view value = trim(line.substr(colon + 1));
      if (name == "content-disposition") p.name = parameter(value, "name");
      else if (name == "content-type") p.content_type = lower(value);
    }
    if (p.name.empty())
      throw ParseError("", "multipart part " + std::to_string(parts.size()) + " has no name");
    p.body = part.substr(header_end + skip);
    parts.push_back(std::move(p));
    at = next;
  }
}

}  // namespace sketchlift::api
