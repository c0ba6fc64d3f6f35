// server/request_id.h — the X-Request-Id every response carries.
#pragma once
#include <string>
#include <string_view>

namespace sketchlift::server {

/// True for an id a client may choose: 1..128 characters of [A-Za-z0-9._-]. Anything
/// else (empty, long, spaces, quotes, control characters) is replaced, so ids are safe
/// in headers, logs and problem documents.
bool is_valid_request_id(std::string_view id);

/// A fresh id: 16 lowercase hex digits from a per-process random generator.
std::string generate_request_id();

/// `client_id` when valid, else a fresh one.
std::string request_id_for(std::string_view client_id);

}  // namespace sketchlift::server
