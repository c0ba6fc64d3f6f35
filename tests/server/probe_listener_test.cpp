// The probe listener (--probe-port): its own threads, only the probe routes, and answers
// while any number of slow clients hold the main port's workers.
#include "tests/server/test_server.h"

#include <atomic>
#include <chrono>
#include <future>
#include <thread>
#include <vector>

namespace sketchlift::server::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

EndpointTable echo_endpoints() {
  EndpointTable t;
  t["/v1/echo"] = [](std::string_view body, std::string_view, const api::RequestContext& ctx) {
    return api::Encoded{std::string(body), std::string(api::media_type(ctx.format))};
  };
  return t;
}

Settings probe_settings() {
  Settings s = test_settings();
  s.probe_port = 0;
  return s;
}

httplib::Client probe_client(TestServer& server) {
  httplib::Client c("127.0.0.1", server.app().probe_port());
  c.set_connection_timeout(5);
  c.set_read_timeout(5);
  return c;
}

TEST(ProbeListenerTest, ServesTheProbeRoutesAndNothingElse) {
  TestServer server(probe_settings(), echo_endpoints());
  ASSERT_GT(server.app().probe_port(), 0);
  EXPECT_NE(server.app().probe_port(), server.port());
  auto c = probe_client(server);
  for (const char* path : {"/livez", "/readyz", "/metrics"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_FALSE(r->get_header_value("X-Request-Id").empty()) << path;
  }
  EXPECT_NE(c.Get("/metrics")->body.find("sketchlift_in_flight_solves 0"), std::string::npos);
  expect_problem(c.Post("/v1/echo", "{}", "application/json"), 404, "not-found");
  expect_problem(c.Get("/openapi.yaml"), 404, "not-found");
  auto post = c.Post("/livez", "", "application/json");
  expect_problem(post, 405, "method-not-allowed");
  EXPECT_EQ(post->get_header_value("Allow"), "GET, HEAD");
  // The main port still has every route.
  auto main = server.client();
  auto echo = main.Post("/v1/echo", "{}", "application/json");
  ASSERT_TRUE(echo);
  EXPECT_EQ(echo->status, 200);
}

TEST(ProbeListenerTest, OffByDefault) {
  TestServer server(test_settings(), echo_endpoints());
  EXPECT_EQ(server.app().probe_port(), -1);
  expect_alive(server);
}

TEST(ProbeListenerTest, ReadyzOnTheProbePortTurns503WhileDraining) {
  TestServer server(probe_settings(), echo_endpoints());
  auto c = probe_client(server);
  ASSERT_EQ(c.Get("/readyz")->status, 200);
  server.app().begin_drain();
  expect_problem(c.Get("/readyz"), 503, "overloaded");
  EXPECT_EQ(c.Get("/livez")->status, 200);
}

// A shutdown() at any moment of listen()'s start-up (here: at once, while listen() waits for
// the probe listener) stops it: listen() returns within seconds each time.
TEST(ProbeListenerTest, ShutdownRightAfterListenStartsIsNeverLost) {
  for (int i = 0; i < 30; ++i) {
    App app(probe_settings(), echo_endpoints());
    ASSERT_GT(app.bind(), 0);
    auto served = std::async(std::launch::async, [&app] { return app.listen(); });
    if (i % 3 == 1) std::this_thread::sleep_for(std::chrono::microseconds(200 * i));
    app.shutdown();
    ASSERT_EQ(served.wait_for(10s), std::future_status::ready) << "attempt " << i;
    EXPECT_TRUE(served.get());
  }
}

// Issue 12: 200 slow connections on the main port, half trickling a header line every
// 200 ms and half silent after a partial header. /livez on the probe port answers each time
// within 100 ms (a behaviour bound, generous for loopback) for as long as they last.
TEST(ProbeListenerTest, LivezAnswersWithin100msWhile200SlowClientsHoldTheMainPort) {
  TestServer server(probe_settings(), echo_endpoints());
  SlowClients slow(server.port(), 200);
  ASSERT_EQ(slow.opened(), 200);
  auto c = probe_client(server);
  LivezTimes t;
  time_livez(c, 3s, 100.0, t);
  EXPECT_GE(t.answered, 20);
  std::cout << "probe /livez under 200 slow clients: " << t.answered << " answers, worst "
            << t.worst_ms << " ms\n";
}

}  // namespace
}  // namespace sketchlift::server::testing
