// core/errors.h — the typed failures every solver may raise.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace sketchlift {

/// One located problem: `pointer` is a JSON pointer into the request ("/cycles/2/1"),
/// or empty when the problem is not tied to one field.
struct ProblemLocation {
  std::string pointer;
  std::string message;
};

/// Base of every sketchlift failure. `kind()` names the problem type ("invalid-input", ...);
/// server/ maps kinds to HTTP status in exactly one place.
class Error : public std::runtime_error {
 public:
  Error(std::string detail, std::vector<ProblemLocation> where = {})
      : std::runtime_error(std::move(detail)), where_(std::move(where)) {}
  virtual const char* kind() const noexcept = 0;
  const std::vector<ProblemLocation>& where() const noexcept { return where_; }

 private:
  std::vector<ProblemLocation> where_;
};

/// Well-formed input that cannot be used: wrong types, NaN, degenerate or inconsistent geometry.
class InvalidInput : public Error {
 public:
  using Error::Error;
  /// Convenience: one problem at one pointer, the detail being the message.
  InvalidInput(const std::string& pointer, const std::string& message)
      : Error(message, {{pointer, message}}) {}
  const char* kind() const noexcept override { return "invalid-input"; }
};

/// Valid input for which the solver finds no answer (e.g. a cycle kind it does not support).
class Unsolvable : public Error {
 public:
  using Error::Error;
  Unsolvable(const std::string& pointer, const std::string& message)
      : Error(message, {{pointer, message}}) {}
  const char* kind() const noexcept override { return "unsolvable"; }
};

/// The compute deadline ran out (or the request was cancelled) before the solver finished.
class DeadlineExceeded : public Error {
 public:
  using Error::Error;
  const char* kind() const noexcept override { return "deadline-exceeded"; }
};

}  // namespace sketchlift
