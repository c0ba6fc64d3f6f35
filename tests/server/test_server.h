// tests/server/test_server.h — an App on an ephemeral port in this process, plus helpers.
#pragma once
#include <Eigen/Core>
#include <httplib.h>
#undef _res

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include "server/app.h"
#include "server/endpoint.h"
#include "server/settings.h"

namespace sketchlift::server::testing {

/// Sanitizer builds run several times slower (CMakeLists.txt): client timeouts stretch too.
#ifdef SKETCHLIFT_TIME_SCALE
inline constexpr int kTimeScale = SKETCHLIFT_TIME_SCALE;
#else
inline constexpr int kTimeScale = 1;
#endif

/// Settings for tests: any free port, quiet log unless SKETCHLIFT_TEST_LOG is set.
inline Settings test_settings() {
  Settings s;
  s.host = "127.0.0.1";
  s.port = 0;
  s.log_level = std::getenv("SKETCHLIFT_TEST_LOG") ? "info" : "off";
  s.max_concurrent_solves = 2;
  s.queue_size = 2;
  s.drain_grace_seconds = 5;
  return s;
}

/// Runs an App on a background thread for the lifetime of the object.
class TestServer {
 public:
  TestServer(Settings settings, EndpointTable endpoints)
      : app_(std::make_unique<App>(std::move(settings), std::move(endpoints))) {
    port_ = app_->bind();
    EXPECT_GT(port_, 0);
    thread_ = std::thread([this] { app_->listen(); });
  }
  ~TestServer() {
    if (!stopped_) app_->shutdown();
    thread_.join();
  }
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  int port() const { return port_; }
  App& app() { return *app_; }
  /// Shuts down now (graceful path); the destructor then only joins.
  void shutdown() {
    stopped_ = true;
    app_->shutdown();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(5);
    c.set_read_timeout(20 * kTimeScale);
    return c;
  }

 private:
  std::unique_ptr<App> app_;
  int port_ = -1;
  bool stopped_ = false;
  std::thread thread_;
};

/// Parses a problem+json body; fails the test when it is not one with the right shape.
inline nlohmann::json expect_problem(const httplib::Result& r, int status, const std::string& kind) {
  EXPECT_TRUE(r) << "no response";
  if (!r) return {};
  EXPECT_EQ(r->status, status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
  const auto doc = nlohmann::json::parse(r->body, nullptr, false);
  EXPECT_TRUE(doc.is_object()) << r->body;
  if (!doc.is_object()) return {};
  EXPECT_EQ(doc.value("type", ""), "/problems/" + kind);
  EXPECT_EQ(doc.value("status", 0), status);
  EXPECT_TRUE(doc.contains("title") && doc["title"].is_string() && !doc["title"].get<std::string>().empty());
  EXPECT_TRUE(doc.contains("detail") && doc["detail"].is_string());
  EXPECT_EQ(doc.value("instance", ""), r->get_header_value("X-Request-Id"));
  EXPECT_FALSE(r->get_header_value("X-Request-Id").empty());
  EXPECT_TRUE(doc.contains("errors") && doc["errors"].is_array());
  return doc;
}

/// A loopback connection to `port` that has sent `bytes`; -1 on failure. The caller closes it.
inline int open_sent(int port, const std::string& bytes) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(bytes.size())) {
    if (fd >= 0) ::close(fd);
    return -1;
  }
  return fd;
}

/// Sends `bytes` as they are on a new loopback connection and returns everything the server
/// answers until it closes the connection or stays silent for `timeout_seconds`.
inline std::string raw_exchange(int port, const std::string& bytes, double timeout_seconds = 3.0) {
  const int fd = open_sent(port, bytes);
  if (fd < 0) return {};
  timeval tv{static_cast<time_t>(timeout_seconds),
             static_cast<suseconds_t>((timeout_seconds - static_cast<time_t>(timeout_seconds)) * 1e6)};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string reply;
  char buf[4096];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) reply.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  return reply;
}

/// `count` connections to `port` that have sent a partial /livez header: every second one goes
/// silent, the others send one more header line every 200 ms until destroyed.
class SlowClients {
 public:
  SlowClients(int port, int count) {
    for (int i = 0; i < count; ++i) {
      const int fd = open_sent(port, "GET /livez HTTP/1.1\r\nHost: x\r\n");
      if (fd < 0) return;  // opened() < count tells the test
      (i % 2 ? silent_ : trickling_).push_back(fd);
    }
    trickle_ = std::thread([this] {
      for (int n = 0; !stop_; ++n) {
        const std::string line = "X-Slow-" + std::to_string(n) + ": 1\r\n";
        for (int fd : trickling_) ::send(fd, line.data(), line.size(), MSG_NOSIGNAL);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
  }
  ~SlowClients() {
    stop_ = true;
    if (trickle_.joinable()) trickle_.join();
    for (int fd : trickling_) ::close(fd);
    for (int fd : silent_) ::close(fd);
  }
  SlowClients(const SlowClients&) = delete;
  SlowClients& operator=(const SlowClients&) = delete;

  int opened() const { return static_cast<int>(trickling_.size() + silent_.size()); }

 private:
  std::vector<int> trickling_, silent_;
  std::atomic<bool> stop_{false};
  std::thread trickle_;
};

/// GET /livez through `client` every 20 ms for `duration`; each must answer 200 within
/// `limit_ms`. Counts the answers and the slowest one.
struct LivezTimes {
  int answered = 0;
  double worst_ms = 0.0;
};
inline void time_livez(httplib::Client& client, std::chrono::milliseconds duration, double limit_ms,
                       LivezTimes& out) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + duration;
  while (Clock::now() < until) {
    const auto start = Clock::now();
    auto r = client.Get("/livez");
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    ASSERT_TRUE(r) << "request " << out.answered << " got no answer";
    EXPECT_EQ(r->status, 200);
    EXPECT_LT(ms, limit_ms) << "request " << out.answered;
    out.worst_ms = std::max(out.worst_ms, ms);
    ++out.answered;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

/// The process still serves after whatever the test sent.
inline void expect_alive(const TestServer& server) {
  auto c = server.client();
  auto r = c.Get("/livez");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

}  // namespace sketchlift::server::testing
