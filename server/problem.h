// server/problem.h — RFC 9457 problem details, and the one map from failure kinds to HTTP status.
#pragma once
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.h"

namespace sketchlift::server {

/// Failures only the HTTP layer detects. They are Errors like core's and api's, so the
/// same single mapping (problem_from_exception) turns all of them into a status.
class NotFound : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "not-found"; }
};
class MethodNotAllowed : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "method-not-allowed"; }
};
class Unauthorized : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "unauthorized"; }
};
/// Admission queue full, or the server is draining. 503 with Retry-After.
class Overloaded : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "overloaded"; }
};

/// One problem+json document (API.md "Errors").
struct Problem {
  int status = 500;
  std::string kind = "internal";  ///< type is "/problems/<kind>"
  std::string title = "Internal error";
  std::string detail;
  std::vector<ProblemLocation> errors;
  bool retry_after = false;       ///< the answer should carry Retry-After
  bool internal = false;          ///< a defect: detail is generic, the cause goes to the log only
};

/// THE mapping from a caught exception to its problem: sketchlift::Error kinds get their
/// status (invalid-input 422, unsolvable 422, deadline-exceeded 504, parse-error 400,
/// too-large 413, unsupported-media-type 415, unauthorized 401, overloaded 503, not-found
/// 404, method-not-allowed 405); nlohmann::json parse errors that escape api/ get 400;
/// anything else is 500 "internal" with a detail that leaks nothing.
Problem problem_from_exception(std::exception_ptr error);

/// The application/problem+json body; `instance` is the request id.
std::string problem_json(const Problem& problem, std::string_view instance);

/// What the exception says, for logs (never for clients when it is internal).
std::string describe_exception(std::exception_ptr error);

}  // namespace sketchlift::server
