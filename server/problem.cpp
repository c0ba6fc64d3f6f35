#include "server/problem.h"

#include <array>
#include <nlohmann/json.hpp>

namespace sketchlift::server {
namespace {

struct KindInfo {
  std::string_view kind;
  int status;
  std::string_view title;
};

// The single table from failure kind to HTTP status (API.md "Errors").
constexpr std::array<KindInfo, 11> kKinds{{
    {"parse-error", 400, "Malformed body"},
    {"unauthorized", 401, "Unauthorized"},
    {"not-found", 404, "Not found"},
    {"method-not-allowed", 405, "Method not allowed"},
    {"too-large", 413, "Too large"},
    {"unsupported-media-type", 415, "Unsupported media type"},
    {"invalid-input", 422, "Invalid input"},
    {"unsolvable", 422, "Unsolvable"},
    {"internal", 500, "Internal error"},
    {"overloaded", 503, "Overloaded"},
    {"deadline-exceeded", 504, "Deadline exceeded"},
}};

constexpr std::string_view kInternalDetail =
    "the server failed on this request; report the request id";

Problem make(std::string_view kind, std::string detail, std::vector<ProblemLocation> where) {
  for (const auto& info : kKinds) {
    if (info.kind != kind) continue;
    Problem p;
    p.status = info.status;
    p.kind = std::string(info.kind);
    p.title = std::string(info.title);
    p.detail = std::move(detail);
    p.errors = std::move(where);
    p.retry_after = info.status == 503;
    p.internal = info.status == 500;
    if (p.internal) {
      p.detail = std::string(kInternalDetail);
      p.errors.clear();
    }
    return p;
  }
  return make("internal", "", {});  // an Error kind nobody mapped is a defect
}

}  // namespace

Problem problem_from_exception(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    return make(e.kind(), e.what(), e.where());
  } catch (const nlohmann::json::parse_error& e) {
    // Defensive: api/ converts JSON syntax errors to ParseError itself.
    return make("parse-error", "body is not valid JSON", {{"", "body is not valid JSON"}});
  } catch (...) {
    return make("internal", "", {});
  }
}

std::string problem_json(const Problem& problem, std::string_view instance) {
  nlohmann::ordered_json doc;
  doc["type"] = "/problems/" + problem.kind;
  doc["title"] = problem.title;
  doc["status"] = problem.status;
  doc["detail"] = problem.detail;
  doc["instance"] = std::string(instance);
  auto errors = nlohmann::ordered_json::array();
  for (const auto& e : problem.errors)
    errors.push_back({{"pointer", e.pointer}, {"message", e.message}});
  doc["errors"] = std::move(errors);
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string describe_exception(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    return std::string(e.kind()) + ": " + e.what();
  } catch (const std::exception& e) {
    return std::string("std::exception: ") + e.what();
  } catch (...) {
    return "unknown exception";
  }
}

}  // namespace sketchlift::server
