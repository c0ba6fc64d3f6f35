// Whole HTTP requests (request line, headers, framing, body) as a client sends them, through
// the real stack: server/http_server.cpp's connection buffer and header stage, httplib's
// parser and server/app.cpp's checks, routes and error map. The /v1 routes run the real api/
// parsers but never solve. Oracles: the server answers no 5xx other than 503 (an untyped
// exception is a 500), and it closes the connection once the client has finished sending.
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "api/canvas_request.h"
#include "api/curves_request.h"
#include "api/pose_from_gesture_endpoint.h"
#include "server/app.h"
#include "server/endpoint.h"
#include "server/settings.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using namespace sketchlift;

template <class Parse>
server::Endpoint parse_only(Parse parse) {
  return [parse](std::string_view body, std::string_view content_type, const api::RequestContext& context) {
    parse(body, content_type, context.limits);
    return api::Encoded{"{}", "application/json"};
  };
}

/// One App for the whole run, on a free loopback port.
struct Server {
  Server() {
    server::Settings s;
    s.host = "127.0.0.1";
    s.port = 0;
    s.log_level = "off";
    s.max_concurrent_solves = 2;
    s.body_limit = 256 * 1024;
    s.header_timeout_seconds = 2;
    s.read_timeout_seconds = 2;
    s.write_timeout_seconds = 2;
    server::EndpointTable table;
    table["/v1/quadrangulate"] = parse_only([](auto body, auto type, const auto& limits) {
      api::parse_curves_body(body, type, limits);
    });
    table["/v1/build-canvas"] = parse_only([](auto body, auto type, const auto& limits) {
      api::check_canvas_media_type(type);
      api::parse_canvas_request(body, limits);
    });
    table["/v1/pose-from-gesture"] = parse_only([](auto body, auto type, const auto& limits) {
      api::parse_pose_request(body, type, limits);
    });
    app = std::make_unique<server::App>(s, std::move(table));
    port = app->bind();
    if (port <= 0) __builtin_trap();
    thread = std::thread([this] { app->listen(); });
  }
  ~Server() {
    app->shutdown();
    thread.join();
  }
  std::unique_ptr<server::App> app;
  int port = -1;
  std::thread thread;
};

/// Sends `bytes`, half-closes, and returns everything answered; nullopt when the server
/// keeps the connection open for 10 s after the client finished.
std::optional<std::string> exchange(int port, std::string_view bytes) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) __builtin_trap();
  const linger no_time_wait{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &no_time_wait, sizeof no_time_wait);
  timeval tv{10, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) __builtin_trap();
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server closed early (a refused request); read what it said
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  std::string reply;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n > 0) {
      reply.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      ::close(fd);
      return std::nullopt;
    }
    break;  // closed (or reset)
  }
  ::close(fd);
  return reply;
}

/// Whether a status line "HTTP/1.1 5xx <reason>\r\n" other than 503 is in `reply`. A body
/// may follow the previous response without a line break, but no body here holds a raw CR LF
/// (JSON escapes it), so the CR LF after the reason phrase marks a real status line.
bool any_server_error(const std::string& reply) {
  for (std::size_t at = 0; (at = reply.find("HTTP/1.1 5", at)) != std::string::npos; ++at) {
    if (at + 12 > reply.size() || !std::isdigit(static_cast<unsigned char>(reply[at + 10])) ||
        !std::isdigit(static_cast<unsigned char>(reply[at + 11])))
      continue;
    std::size_t end = at + 12;
    while (end < reply.size() && (std::isalpha(static_cast<unsigned char>(reply[end])) || reply[end] == ' '))
      ++end;
    if (reply.compare(end, 2, "\r\n") != 0) continue;
    if (reply.compare(at, 12, "HTTP/1.1 503") != 0) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Server server;
  const auto reply = exchange(server.port, sketchlift::fuzz::bytes(data, size));
  if (!reply) {
    std::fprintf(stderr, "http_fuzz: the connection stayed open after the client finished\n");
    __builtin_trap();
  }
  if (std::getenv("SKETCHLIFT_FUZZ_VERBOSE")) std::fprintf(stderr, "%s\n", reply->c_str());
  if (any_server_error(*reply)) {
    std::fprintf(stderr, "http_fuzz: a 5xx answer:\n%s\n", reply->c_str());
    __builtin_trap();
  }
  return 0;
}
