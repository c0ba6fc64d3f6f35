#include "server/request_id.h"

#include <cstdint>
#include <mutex>
#include <random>

namespace sketchlift::server {

bool is_valid_request_id(std::string_view id) {
  if (id.empty() || id.size() > 128) return false;
  for (char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string generate_request_id() {
  static std::mutex mutex;
  static std::mt19937_64 engine{std::random_device{}()};
  std::uint64_t value;
  {
    std::lock_guard lock(mutex);
    value = engine();
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4) id[i] = kHex[value & 0xf];
  return id;
}

std::string request_id_for(std::string_view client_id) {
  return is_valid_request_id(client_id) ? std::string(client_id) : generate_request_id();
}

}  // namespace sketchlift::server
