// api/errors.h — failures that only the wire layer can detect. Core's typed errors
// (core/errors.h) cover the rest; server/ maps all of them to HTTP status in one place.
#pragma once
#include "core/errors.h"

namespace sketchlift::api {

/// The body is not parseable at all (JSON, SVG, OBJ or glTF syntax). HTTP 400.
class ParseError : public Error {
 public:
  using Error::Error;
  ParseError(const std::string& pointer, const std::string& message)
      : Error(message, {{pointer, message}}) {}
  const char* kind() const noexcept override { return "parse-error"; }
};

/// The body, or a count inside it (points, curves, strokes, joints, triangles), is over
/// its limit. HTTP 413.
class TooLarge : public Error {
 public:
  using Error::Error;
  TooLarge(const std::string& pointer, const std::string& message)
      : Error(message, {{pointer, message}}) {}
  const char* kind() const noexcept override { return "too-large"; }
};

/// The endpoint does not accept this media type. HTTP 415.
class UnsupportedMediaType : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "unsupported-media-type"; }
};

}  // namespace sketchlift::api
