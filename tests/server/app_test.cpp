// In-process HTTP tests of server/app.h against injected fake endpoints.
#include "tests/server/test_server.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <regex>
#include <sstream>

#include "api/errors.h"
#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::server::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

/// A gate the slow fake endpoint waits on, so tests decide when it finishes.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  int entered = 0;
  bool open = false;

  void enter_and_wait(const api::RequestContext& ctx) {
    std::unique_lock lock(mutex);
    ++entered;
    cv.notify_all();
    const Deadline deadline(ctx.default_max_seconds, ctx.cancel);
    while (!open) {
      cv.wait_for(lock, 5ms);
      deadline.check("gate");
    }
  }
  void wait_entered(int n) {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return entered >= n; }));
  }
  void release() {
    std::lock_guard lock(mutex);
    open = true;
    cv.notify_all();
  }
};

/// What the echo endpoint saw.
struct Seen {
  std::mutex mutex;
  std::string content_type;
  api::OutputFormat format = api::OutputFormat::json;
  bool diagnostics = false;
  double default_max_seconds = 0;
  bool has_cancel = false;
};

EndpointTable fake_endpoints(Gate& gate, Seen& seen) {
  EndpointTable t;
  t["/v1/echo"] = [&seen](std::string_view body, std::string_view type,
                          const api::RequestContext& ctx) {
    std::lock_guard lock(seen.mutex);
    seen.content_type = std::string(type);
    seen.format = ctx.format;
    seen.diagnostics = ctx.diagnostics_svg;
    seen.default_max_seconds = ctx.default_max_seconds;
    seen.has_cancel = ctx.cancel != nullptr;
    return api::Encoded{"echo:" + std::string(body), std::string(api::media_type(ctx.format))};
  };
  t["/v1/throw"] = [](std::string_view body, std::string_view,
                      const api::RequestContext&) -> api::Encoded {
    if (body == "invalid-input") throw InvalidInput("/curves/3/points", "needs 2 points");
    if (body == "unsolvable") throw Unsolvable("/cycles/0", "odd cycle unsupported");
    if (body == "deadline-exceeded") throw DeadlineExceeded("deadline ran out in stage solve");
    if (body == "parse-error") throw api::ParseError("", "unexpected end of input at byte 7");
    if (body == "too-large") throw api::TooLarge("/curves", "10001 curves; the limit is 10000");
    if (body == "unsupported-media-type")
      throw api::UnsupportedMediaType("text/plain is not accepted");
    if (body == "json-parse") (void)json::parse("{oops");
    if (body == "int") throw 42;
    throw std::logic_error("secret internal detail 0xdeadbeef");
  };
  t["/v1/slow"] = [&gate](std::string_view, std::string_view, const api::RequestContext& ctx) {
    gate.enter_and_wait(ctx);
    return api::Encoded{"{\"done\":true}", "application/json"};
  };
  t["/v1/loop"] = [](std::string_view, std::string_view,
                     const api::RequestContext& ctx) -> api::Encoded {
    const Deadline deadline(ctx.default_max_seconds, ctx.cancel);
    for (;;) deadline.check("loop");
  };
  t["/v1/stage"] = [](std::string_view, std::string_view, const api::RequestContext& ctx) {
    ctx.on_stage("segment", 0.25);
    ctx.on_stage("segment", 0.5);
    return api::Encoded{"{}", "application/json"};
  };
  return t;
}

class AppTest : public ::testing::Test {
 protected:
  std::unique_ptr<TestServer> start(Settings s) {
    return std::make_unique<TestServer>(std::move(s), fake_endpoints(gate_, seen_));
  }
  std::unique_ptr<TestServer> start() { return start(test_settings()); }
  Gate gate_;
  Seen seen_;
};

/// The value of a metric line "name{labels} value" (or -1 when missing).
double metric(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  return -1;
}

TEST_F(AppTest, LivezAndReadyzAnswer200) {
  auto server = start();
  auto c = server->client();
  auto live = c.Get("/livez");
  ASSERT_TRUE(live);
  EXPECT_EQ(live->status, 200);
  EXPECT_EQ(json::parse(live->body)["status"], "alive");
  auto ready = c.Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  EXPECT_EQ(json::parse(ready->body)["status"], "ready");
}

TEST_F(AppTest, MetricsCountRequestsByRouteAndStatus) {
  auto server = start();
  auto c = server->client();
  // One connection: the server finishes (and counts) each request before reading the next.
  c.set_keep_alive(true);
  ASSERT_TRUE(c.Post("/v1/echo", "x", "application/json"));
  ASSERT_TRUE(c.Post("/v1/throw", "invalid-input", "application/json"));
  ASSERT_TRUE(c.Post("/v1/stage", "", "application/json"));
  auto first = c.Get("/metrics");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->status, 200);
  EXPECT_EQ(first->get_header_value("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
  const auto& m = first->body;
  EXPECT_EQ(metric(m, "sketchlift_requests_total{route=\"/v1/echo\",status=\"200\"}"), 1);
  EXPECT_EQ(metric(m, "sketchlift_requests_total{route=\"/v1/throw\",status=\"422\"}"), 1);
  EXPECT_EQ(metric(m, "sketchlift_request_duration_seconds_count{route=\"/v1/echo\"}"), 1);
  EXPECT_EQ(metric(m, "sketchlift_request_duration_seconds_bucket{route=\"/v1/echo\",le=\"+Inf\"}"), 1);
  EXPECT_DOUBLE_EQ(metric(m, "sketchlift_solver_seconds_total{stage=\"segment\"}"), 0.75);
  EXPECT_EQ(metric(m, "sketchlift_in_flight_solves"), 0);
  EXPECT_EQ(metric(m, "sketchlift_queue_depth"), 0);
  EXPECT_NE(m.find("# TYPE sketchlift_request_duration_seconds histogram"), std::string::npos);

  ASSERT_TRUE(c.Post("/v1/echo", "y", "application/json"));
  auto second = c.Get("/metrics");
  ASSERT_TRUE(second);
  EXPECT_EQ(metric(second->body, "sketchlift_requests_total{route=\"/v1/echo\",status=\"200\"}"), 2);
  // The first /metrics scrape was itself counted.
  EXPECT_EQ(metric(second->body, "sketchlift_requests_total{route=\"/metrics\",status=\"200\"}"), 1);
}

TEST_F(AppTest, MetricsLabelUnknownPathsAsOther) {
  auto server = start();
  auto c = server->client();
  c.set_keep_alive(true);
  ASSERT_TRUE(c.Get("/random/a"));
  ASSERT_TRUE(c.Get("/random/b"));
  auto m = c.Get("/metrics");
  ASSERT_TRUE(m);
  EXPECT_EQ(metric(m->body, "sketchlift_requests_total{route=\"other\",status=\"404\"}"), 2);
  EXPECT_EQ(m->body.find("/random/"), std::string::npos);
}

TEST_F(AppTest, OpenApiServedFromConfiguredFile) {
  const auto path = std::filesystem::temp_directory_path() / "sketchlift_app_test_openapi.yaml";
  {
    std::ofstream out(path);
    out << "openapi: 3.1.0\ninfo: {title: test, version: '1'}\n";
  }
  Settings s = test_settings();
  s.openapi_path = path.string();
  auto server = start(s);
  auto c = server->client();
  auto r = c.Get("/openapi.yaml");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/yaml");
  EXPECT_EQ(r->body, "openapi: 3.1.0\ninfo: {title: test, version: '1'}\n");
  std::filesystem::remove(path);
}

TEST_F(AppTest, OpenApiMissingFileIs404Problem) {
  Settings s = test_settings();
  s.openapi_path = "/nonexistent/openapi.yaml";
  auto server = start(s);
  auto c = server->client();
  expect_problem(c.Get("/openapi.yaml"), 404, "not-found");
}

TEST_F(AppTest, RequestIdEchoedWhenSaneElseGenerated) {
  auto server = start();
  auto c = server->client();
  auto echoed = c.Get("/livez", {{"X-Request-Id", "abc.DEF_123-x"}});
  ASSERT_TRUE(echoed);
  EXPECT_EQ(echoed->get_header_value("X-Request-Id"), "abc.DEF_123-x");

  const std::regex generated("[0-9a-f]{16}");
  for (const std::string bad : {std::string("has space"), std::string(129, 'a'),
                                std::string("quote\"d"), std::string("semi;colon")}) {
    auto r = c.Get("/livez", {{"X-Request-Id", bad}});
    ASSERT_TRUE(r);
    EXPECT_TRUE(std::regex_match(r->get_header_value("X-Request-Id"), generated))
        << r->get_header_value("X-Request-Id");
  }
  auto none = c.Get("/livez");
  ASSERT_TRUE(none);
  const auto id1 = none->get_header_value("X-Request-Id");
  EXPECT_TRUE(std::regex_match(id1, generated));
  auto again = c.Get("/livez");
  ASSERT_TRUE(again);
  EXPECT_NE(again->get_header_value("X-Request-Id"), id1);

  // 128 characters is still accepted, and the id is the problem's instance.
  const std::string longest(128, 'z');
  auto problem = c.Post("/v1/throw", {{"X-Request-Id", longest}}, "invalid-input", "application/json");
  auto doc = expect_problem(problem, 422, "invalid-input");
  EXPECT_EQ(doc.value("instance", ""), longest);
}

TEST_F(AppTest, UnknownRouteIs404AndWrongMethodIs405) {
  auto server = start();
  auto c = server->client();
  auto doc = expect_problem(c.Get("/v2/nothing"), 404, "not-found");
  EXPECT_NE(doc.value("detail", "").find("/v2/nothing"), std::string::npos);
  auto get_on_post = c.Get("/v1/echo");
  expect_problem(get_on_post, 405, "method-not-allowed");
  EXPECT_EQ(get_on_post->get_header_value("Allow"), "POST, OPTIONS");
  auto post_on_get = c.Post("/livez", "x", "text/plain");
  expect_problem(post_on_get, 405, "method-not-allowed");
  EXPECT_EQ(post_on_get->get_header_value("Allow"), "GET, HEAD, OPTIONS");
  expect_problem(c.Delete("/v1/echo"), 405, "method-not-allowed");
  expect_alive(*server);
}

struct KindCase {
  const char* body;
  int status;
  const char* kind;
  const char* pointer;  // first errors[].pointer, or nullptr for no entries
};

TEST_F(AppTest, EachExceptionKindMapsToItsProblem) {
  auto server = start();
  auto c = server->client();
  const KindCase cases[] = {
      {"invalid-input", 422, "invalid-input", "/curves/3/points"},
      {"unsolvable", 422, "unsolvable", "/cycles/0"},
      {"deadline-exceeded", 504, "deadline-exceeded", nullptr},
      {"parse-error", 400, "parse-error", ""},
      {"too-large", 413, "too-large", "/curves"},
      {"unsupported-media-type", 415, "unsupported-media-type", nullptr},
      {"json-parse", 400, "parse-error", ""},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.body);
    auto r = c.Post("/v1/throw", k.body, "application/json");
    auto doc = expect_problem(r, k.status, k.kind);
    if (k.pointer) {
      ASSERT_EQ(doc["errors"].size(), 1u);
      EXPECT_EQ(doc["errors"][0]["pointer"], k.pointer);
      EXPECT_FALSE(doc["errors"][0]["message"].get<std::string>().empty());
    } else {
      EXPECT_TRUE(doc["errors"].empty());
    }
    EXPECT_FALSE(r->has_header("Retry-After"));
    expect_alive(*server);
  }
  auto invalid = c.Post("/v1/throw", "invalid-input", "application/json");
  EXPECT_EQ(json::parse(invalid->body)["detail"], "needs 2 points");
  EXPECT_EQ(json::parse(invalid->body)["title"], "Invalid input");
}

TEST_F(AppTest, OtherExceptionsAre500WithoutDetails) {
  auto server = start();
  auto c = server->client();
  for (const char* body : {"logic", "int"}) {
    auto r = c.Post("/v1/throw", body, "application/json");
    auto doc = expect_problem(r, 500, "internal");
    EXPECT_EQ(r->body.find("deadbeef"), std::string::npos);
    EXPECT_EQ(r->body.find("secret"), std::string::npos);
    EXPECT_TRUE(doc["errors"].empty());
    expect_alive(*server);
  }
}

TEST_F(AppTest, ContextCarriesFormatDiagnosticsDeadlineAndContentType) {
  Settings s = test_settings();
  s.default_deadline_seconds = 7;
  auto server = start(s);
  auto c = server->client();
  auto r = c.Post("/v1/echo?format=obj&diagnostics=svg", "body", "model/obj");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "echo:body");
  EXPECT_EQ(r->get_header_value("Content-Type"), "model/obj");
  {
    std::lock_guard lock(seen_.mutex);
    EXPECT_EQ(seen_.content_type, "model/obj");
    EXPECT_EQ(seen_.format, api::OutputFormat::obj);
    EXPECT_TRUE(seen_.diagnostics);
    EXPECT_EQ(seen_.default_max_seconds, 7);
    EXPECT_TRUE(seen_.has_cancel);
  }
  auto by_accept = c.Post("/v1/echo", {{"Accept", "model/gltf-binary"}}, "b", "application/json");
  ASSERT_TRUE(by_accept);
  EXPECT_EQ(by_accept->get_header_value("Content-Type"), "model/gltf-binary");
  {
    std::lock_guard lock(seen_.mutex);
    EXPECT_EQ(seen_.format, api::OutputFormat::glb);
    EXPECT_FALSE(seen_.diagnostics);
  }
  auto bad_format = expect_problem(c.Post("/v1/echo?format=stl", "b", "application/json"), 422,
                                   "invalid-input");
  EXPECT_EQ(bad_format["errors"][0]["pointer"], "/format");
  expect_problem(c.Post("/v1/echo?diagnostics=png", "b", "application/json"), 422, "invalid-input");
  expect_alive(*server);
}

TEST_F(AppTest, BodyOverLimitIs413Problem) {
  Settings s = test_settings();
  s.body_limit = 1024;
  auto server = start(s);
  {
    auto c = server->client();
    auto ok = c.Post("/v1/echo", std::string(1024, 'a'), "application/json");
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->status, 200);
    auto doc = expect_problem(c.Post("/v1/echo", std::string(1025, 'a'), "application/json"), 413,
                              "too-large");
    EXPECT_NE(doc.value("detail", "").find("1024"), std::string::npos);
  }
  {
    // Chunked transfer: no Content-Length to check up front; httplib stops reading at the limit.
    auto c = server->client();
    const std::string chunk(512, 'b');
    int sent = 0;
    auto r = c.Post(
        "/v1/echo",
        [&](size_t, httplib::DataSink& sink) {
          if (sent++ < 4)
            sink.write(chunk.data(), chunk.size());
          else
            sink.done();
          return true;
        },
        "application/json");
    expect_problem(r, 413, "too-large");
  }
  expect_alive(*server);
}

TEST_F(AppTest, AmbiguousBodyLengthIs400AndNeverReachesTheSolver) {
  auto server = start(test_settings());
  const std::string two_lengths =
      "POST /v1/echo HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
      "Content-Length: 2\r\nContent-Length: 7\r\n\r\n{}";
  const std::string reply = raw_exchange(server->port(), two_lengths);
  EXPECT_EQ(reply.rfind("HTTP/1.1 400", 0), 0u) << reply;
  EXPECT_NE(reply.find("conflicting Content-Length"), std::string::npos) << reply;
  EXPECT_NE(reply.find("application/problem+json"), std::string::npos);
  const std::string both =
      "POST /v1/echo HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
      "Content-Length: 2\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n";
  const std::string reply2 = raw_exchange(server->port(), both);
  EXPECT_EQ(reply2.rfind("HTTP/1.1 400", 0), 0u) << reply2;
  // The same value twice is not ambiguous.
  const std::string same =
      "POST /v1/echo HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
      "Content-Length: 2\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}";
  EXPECT_EQ(raw_exchange(server->port(), same).rfind("HTTP/1.1 200", 0), 0u);
  expect_alive(*server);
}

TEST_F(AppTest, AdmissionFullAnswers503WithRetryAfterWhileLivezAnswers) {
  Settings s = test_settings();
  s.max_concurrent_solves = 1;
  s.queue_size = 0;
  s.retry_after_seconds = 3;
  auto server = start(s);
  auto first = std::async(std::launch::async, [&] {
    auto c = server->client();
    return c.Post("/v1/slow", "", "application/json");
  });
  gate_.wait_entered(1);
  {
    auto c = server->client();
    auto second = c.Post("/v1/slow", "", "application/json");
    expect_problem(second, 503, "overloaded");
    EXPECT_EQ(second->get_header_value("Retry-After"), "3");
    auto m = c.Get("/metrics");
    ASSERT_TRUE(m);
    EXPECT_EQ(metric(m->body, "sketchlift_in_flight_solves"), 1);
    expect_alive(*server);
  }
  gate_.release();
  auto r = first.get();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "{\"done\":true}");
}

TEST_F(AppTest, QueuedSolveWaitsForAFreeSlot) {
  Settings s = test_settings();
  s.max_concurrent_solves = 1;
  s.queue_size = 1;
  auto server = start(s);
  auto first = std::async(std::launch::async, [&] {
    auto c = server->client();
    return c.Post("/v1/slow", "", "application/json");
  });
  gate_.wait_entered(1);
  auto queued = std::async(std::launch::async, [&] {
    auto c = server->client();
    return c.Post("/v1/slow", "", "application/json");
  });
  // Wait until the second one is in the queue (metrics gauge), then a third is refused.
  auto c = server->client();
  for (int i = 0; i < 1000; ++i) {
    auto m = c.Get("/metrics");
    if (m && metric(m->body, "sketchlift_queue_depth") == 1) break;
    std::this_thread::sleep_for(5ms);
  }
  expect_problem(c.Post("/v1/slow", "", "application/json"), 503, "overloaded");
  gate_.release();
  ASSERT_TRUE(first.get());
  auto second = queued.get();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 200);
  EXPECT_EQ(gate_.entered, 2);
}

TEST_F(AppTest, DeadlineRunningOutIs504) {
  Settings s = test_settings();
  s.default_deadline_seconds = 0.2;
  auto server = start(s);
  auto c = server->client();
  auto doc = expect_problem(c.Post("/v1/loop", "", "application/json"), 504, "deadline-exceeded");
  EXPECT_NE(doc.value("detail", "").find("loop"), std::string::npos);
  expect_alive(*server);
}

TEST_F(AppTest, BearerAuthGuardsSolvesButNotProbes) {
  Settings s = test_settings();
  s.api_key = "s3cret-key";
  auto server = start(s);
  auto c = server->client();
  auto missing = c.Post("/v1/echo", "x", "application/json");
  expect_problem(missing, 401, "unauthorized");
  EXPECT_EQ(missing->get_header_value("WWW-Authenticate"), "Bearer realm=\"sketchlift\"");
  expect_problem(c.Post("/v1/echo", {{"Authorization", "Bearer s3cret-kez"}}, "x", "application/json"),
                 401, "unauthorized");
  expect_problem(c.Post("/v1/echo", {{"Authorization", "Basic s3cret-key"}}, "x", "application/json"),
                 401, "unauthorized");
  expect_problem(c.Get("/openapi.yaml"), 401, "unauthorized");
  auto ok = c.Post("/v1/echo", {{"Authorization", "Bearer s3cret-key"}}, "x", "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  auto lower = c.Post("/v1/echo", {{"Authorization", "bearer s3cret-key"}}, "x", "application/json");
  ASSERT_TRUE(lower);
  EXPECT_EQ(lower->status, 200);
  for (const char* open : {"/livez", "/readyz", "/metrics"}) {
    auto r = c.Get(open);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << open;
  }
}

TEST_F(AppTest, CorsAllowListAndPreflight) {
  Settings s = test_settings();
  s.cors_origins = "https://app.example.com, https://other.example.com";
  auto server = start(s);
  auto c = server->client();
  auto allowed = c.Post("/v1/echo", {{"Origin", "https://app.example.com"}}, "x", "application/json");
  ASSERT_TRUE(allowed);
  EXPECT_EQ(allowed->status, 200);
  EXPECT_EQ(allowed->get_header_value("Access-Control-Allow-Origin"), "https://app.example.com");
  EXPECT_NE(allowed->get_header_value("Access-Control-Expose-Headers").find("X-Request-Id"),
            std::string::npos);
  EXPECT_EQ(allowed->get_header_value("Vary"), "Origin");

  auto denied = c.Post("/v1/echo", {{"Origin", "https://evil.example.com"}}, "x", "application/json");
  ASSERT_TRUE(denied);
  EXPECT_EQ(denied->status, 200);  // the browser, not the server, blocks the read
  EXPECT_FALSE(denied->has_header("Access-Control-Allow-Origin"));

  // Errors carry CORS headers too, so a browser app can read the problem.
  auto problem = c.Post("/v1/throw", {{"Origin", "https://other.example.com"}}, "unsolvable",
                        "application/json");
  expect_problem(problem, 422, "unsolvable");
  EXPECT_EQ(problem->get_header_value("Access-Control-Allow-Origin"), "https://other.example.com");

  auto preflight = c.Options("/v1/echo", {{"Origin", "https://app.example.com"},
                                          {"Access-Control-Request-Method", "POST"},
                                          {"Access-Control-Request-Headers", "content-type"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "https://app.example.com");
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Methods").find("POST"),
            std::string::npos);
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Headers").find("Content-Type"),
            std::string::npos);

  auto denied_preflight = c.Options("/v1/echo", {{"Origin", "https://evil.example.com"},
                                                 {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(denied_preflight);
  EXPECT_FALSE(denied_preflight->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(denied_preflight->has_header("Access-Control-Allow-Methods"));
}

TEST_F(AppTest, CorsWildcardAllowsAnyOriginAndPreflightSkipsAuth) {
  Settings s = test_settings();
  s.cors_origins = "*";
  s.api_key = "k";
  auto server = start(s);
  auto c = server->client();
  auto preflight = c.Options("/v1/echo", {{"Origin", "http://localhost:5173"},
                                          {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "*");
  auto r = c.Get("/livez", {{"Origin", "http://anything"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->get_header_value("Access-Control-Allow-Origin"), "*");
}

TEST_F(AppTest, GracefulDrainFinishesInFlightAndRefusesNewWork) {
  auto server = start();
  auto in_flight = std::async(std::launch::async, [&] {
    auto c = server->client();
    return c.Post("/v1/slow", "", "application/json");
  });
  gate_.wait_entered(1);
  auto stopping = std::async(std::launch::async, [&] { server->shutdown(); });
  auto c = server->client();
  for (int i = 0; i < 1000; ++i) {
    auto r = c.Get("/readyz");
    if (r && r->status == 503) break;
    std::this_thread::sleep_for(2ms);
  }
  auto ready = c.Get("/readyz");
  expect_problem(ready, 503, "overloaded");
  EXPECT_TRUE(ready->has_header("Retry-After"));
  expect_problem(c.Post("/v1/echo", "x", "application/json"), 503, "overloaded");
  expect_alive(*server);
  gate_.release();
  auto r = in_flight.get();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "{\"done\":true}");
  stopping.get();  // listen() has returned: the thread joins in the destructor
}

TEST_F(AppTest, DrainCancelsSolvesStillRunningAfterTheGrace) {
  Settings s = test_settings();
  s.drain_grace_seconds = 0.1;
  auto server = start(s);
  auto in_flight = std::async(std::launch::async, [&] {
    auto c = server->client();
    return c.Post("/v1/slow", "", "application/json");  // the gate never opens
  });
  gate_.wait_entered(1);
  server->shutdown();
  auto r = in_flight.get();
  expect_problem(r, 504, "deadline-exceeded");
}

}  // namespace
}  // namespace sketchlift::server::testing
