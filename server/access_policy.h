// server/access_policy.h — who may call: bearer-token auth and the CORS allow-list.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sketchlift::server {

/// Compares in time that depends only on the lengths, not on where the strings differ.
bool constant_time_equal(std::string_view a, std::string_view b);

/// True when no key is configured, or `authorization` is "Bearer <key>" (scheme
/// case-insensitive, as RFC 7235 says) with the right key.
bool bearer_authorized(std::string_view api_key, std::string_view authorization);

/// The CORS allow-list: exact origins ("https://app.example.com") or "*" for any.
class CorsPolicy {
 public:
  CorsPolicy() = default;
  explicit CorsPolicy(std::vector<std::string> origins);

  bool enabled() const { return any_ || !origins_.empty(); }
  /// The Access-Control-Allow-Origin value for a request from `origin`, or empty when that
  /// origin is not allowed (then no CORS header is sent and the browser blocks the read).
  std::string allow_origin(std::string_view origin) const;

 private:
  bool any_ = false;
  std::vector<std::string> origins_;
};

}  // namespace sketchlift::server
