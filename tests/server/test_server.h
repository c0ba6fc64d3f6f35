// tests/server/test_server.h — an App on an ephemeral port in this process, plus helpers.
#pragma once
#include <Eigen/Core>
#include <httplib.h>
#undef _res

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "server/app.h"
#include "server/endpoint.h"
#include "server/settings.h"

namespace sketchlift::server::testing {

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
    c.set_read_timeout(20);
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

/// The process still serves after whatever the test sent.
inline void expect_alive(const TestServer& server) {
  auto c = server.client();
  auto r = c.Get("/livez");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

}  // namespace sketchlift::server::testing
