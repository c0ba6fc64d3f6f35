// server/http_server.h through the App: pipelining, slow clients off the workers, the
// header deadline and the connection cap.
#include "tests/server/test_server.h"

#include <poll.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <memory>
#include <chrono>
#include <regex>
#include <vector>

namespace sketchlift::server::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

EndpointTable echo_endpoints() {
  EndpointTable t;
  t["/v1/echo"] = [](std::string_view body, std::string_view, const api::RequestContext& ctx) {
    return api::Encoded{"echo:" + std::string(body), std::string(api::media_type(ctx.format))};
  };
  return t;
}

/// Reads what arrives within `wait`; sets `closed` when the peer closed the connection.
std::string read_some(int fd, std::chrono::milliseconds wait, bool& closed) {
  std::string got;
  closed = false;
  const auto until = Clock::now() + wait;
  char buf[4096];
  while (Clock::now() < until) {
    pollfd p{fd, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (::poll(&p, 1, static_cast<int>(std::max<long long>(left.count(), 0))) <= 0) break;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) {
      closed = true;
      break;
    }
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got;
}

/// True once the server has closed `fd`, waiting at most `wait`.
bool closed_within(int fd, std::chrono::milliseconds wait) {
  bool closed = false;
  const auto until = Clock::now() + wait;
  while (!closed && Clock::now() < until) read_some(fd, 50ms, closed);
  return closed;
}

std::vector<std::string> statuses(const std::string& replies) {
  std::vector<std::string> out;
  const std::regex status("HTTP/1\\.1 (\\d{3}) ");
  for (std::sregex_iterator it(replies.begin(), replies.end(), status), end; it != end; ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(HttpServerTest, PipelinedRequestsInOneWriteAreAllAnsweredInOrder) {
  TestServer server(test_settings(), echo_endpoints());
  const std::string reply = raw_exchange(
      server.port(),
      "GET /livez HTTP/1.1\r\nHost: x\r\n\r\n"
      "POST /v1/echo HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
      "Content-Length: 7\r\n\r\n{\"a\":1}"
      "GET /readyz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(statuses(reply), (std::vector<std::string>{"200", "200", "200"})) << reply;
  const auto alive = reply.find("\"alive\"");
  const auto echo = reply.find("echo:{\"a\":1}");
  const auto ready = reply.find("\"ready\"");
  ASSERT_NE(echo, std::string::npos) << reply;
  EXPECT_LT(alive, echo);
  EXPECT_LT(echo, ready);
  expect_alive(server);
}

// 200 connections trickling or stalling their headers wait on the epoll thread, not on the
// 8 workers: /livez on the main port itself answers within 100 ms throughout.
TEST(HttpServerTest, MainPortAnswersWithin100msWhile200SlowClientsHoldConnections) {
  Settings s = test_settings();
  s.threads = 8;
  TestServer server(s, echo_endpoints());
  SlowClients slow(server.port(), 200);
  ASSERT_EQ(slow.opened(), 200);
  auto c = server.client();
  LivezTimes t;
  time_livez(c, 2s, 100.0, t);
  EXPECT_GE(t.answered, 10);
}

// A request's headers must be complete within --header-timeout of its first byte, however
// steadily they trickle; an idle keep-alive connection gets --keep-alive-timeout.
TEST(HttpServerTest, HeaderDeadlineClosesTricklingAndSilentClients) {
  Settings s = test_settings();
  s.header_timeout_seconds = 0.5;
  s.keep_alive_seconds = 30;
  TestServer server(s, echo_endpoints());
  const int silent = open_sent(server.port(), "GET /livez HTTP/1.1\r\n");
  const int trickling = open_sent(server.port(), "GET /livez HTTP/1.1\r\n");
  const int idle = open_sent(server.port(), "");
  ASSERT_GE(silent, 0);
  ASSERT_GE(trickling, 0);
  ASSERT_GE(idle, 0);
  bool trickle_closed = false;
  const auto start = Clock::now();
  for (int n = 0; n < 40 && !trickle_closed; ++n) {  // a header line every 100 ms, up to 4 s
    const std::string line = "X-" + std::to_string(n) + ": 1\r\n";
    if (::send(trickling, line.data(), line.size(), MSG_NOSIGNAL) < 0) break;
    read_some(trickling, 100ms, trickle_closed);
  }
  const double trickle_s = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_TRUE(trickle_closed || closed_within(trickling, 1s));
  EXPECT_LT(trickle_s, 3.0) << "the trickling client lasted " << trickle_s << " s";
  EXPECT_TRUE(closed_within(silent, 3s));
  bool idle_closed = false;
  read_some(idle, 10ms, idle_closed);
  EXPECT_FALSE(idle_closed) << "an idle connection has the keep-alive timeout, not the header one";
  for (int fd : {silent, trickling, idle}) ::close(fd);
  expect_alive(server);
}

// A header block past 64 KiB without its blank line closes the connection; no worker waits
// for the rest of an endless line.
TEST(HttpServerTest, EndlessHeaderLineClosesTheConnection) {
  TestServer server(test_settings(), echo_endpoints());
  const int fd = open_sent(server.port(), "GET /livez HTTP/1.1\r\nX-Long: " + std::string(70 * 1024, 'a'));
  ASSERT_GE(fd, 0);
  bool closed = false;
  const std::string reply = read_some(fd, 3s, closed);
  EXPECT_TRUE(closed);
  EXPECT_TRUE(reply.empty()) << reply.substr(0, 200);
  ::close(fd);
  expect_alive(server);
}

/// The value of `name` in a /metrics text, or -1.
double gauge(const std::string& text, const std::string& name) {
  const auto at = text.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stod(text.substr(at + name.size() + 2));
}

TEST(HttpServerTest, MetricsCountOpenConnections) {
  Settings s = test_settings();
  s.probe_port = 0;
  TestServer server(s, echo_endpoints());
  httplib::Client probes("127.0.0.1", server.app().probe_port());
  std::vector<int> fds;
  for (int i = 0; i < 5; ++i) fds.push_back(open_sent(server.port(), "GET /livez HTTP/1.1\r\n"));
  double open = -1;
  for (int i = 0; i < 100 && open != 5; ++i, std::this_thread::sleep_for(20ms))
    open = gauge(probes.Get("/metrics")->body, "sketchlift_open_connections");
  EXPECT_EQ(open, 5);
  for (int fd : fds) ::close(fd);
  for (int i = 0; i < 100 && open != 0; ++i, std::this_thread::sleep_for(20ms))
    open = gauge(probes.Get("/metrics")->body, "sketchlift_open_connections");
  EXPECT_EQ(open, 0);
}

// Past --max-connections the longest-idle connection is closed first, before one that is
// sending a request.
TEST(HttpServerTest, ConnectionCapShedsTheIdleConnectionFirst) {
  Settings s = test_settings();
  s.max_connections = 2;
  s.keep_alive_seconds = 30;
  TestServer server(s, echo_endpoints());
  const int idle = open_sent(server.port(), "GET /livez HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_GE(idle, 0);
  bool closed = false;
  ASSERT_EQ(statuses(read_some(idle, 500ms, closed)), std::vector<std::string>{"200"});
  ASSERT_FALSE(closed);
  const int partial = open_sent(server.port(), "GET /livez HTTP/1.1\r\n");
  ASSERT_GE(partial, 0);
  std::this_thread::sleep_for(100ms);  // both are waiting on the epoll thread now
  const std::string reply = raw_exchange(server.port(), "GET /readyz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(statuses(reply), std::vector<std::string>{"200"}) << reply;
  EXPECT_TRUE(closed_within(idle, 2s)) << "the idle connection was not shed";
  bool partial_closed = false;
  read_some(partial, 10ms, partial_closed);
  EXPECT_FALSE(partial_closed) << "the connection sending a request was shed before the idle one";
  const std::string rest = "\r\n";
  ::send(partial, rest.data(), rest.size(), MSG_NOSIGNAL);
  EXPECT_EQ(statuses(read_some(partial, 500ms, partial_closed)), std::vector<std::string>{"200"});
  ::close(idle);
  ::close(partial);
}

/// Resident set size of this process in bytes (/proc/self/statm).
[[maybe_unused]] std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// A solve's freed working set goes back to the OS once its answer is written: the endpoint
// below allocates 64 MiB in 4 KiB blocks (heap memory, not mmap), keeps one small block
// alive above them (so the heap top cannot simply shrink) and frees the rest. Without
// malloc_trim all of it stayed resident (measured: 9 MiB before, 265 MiB after a 256 MiB
// run); the test asserts that under 16 MiB stay.
TEST(HttpServerTest, FreedSolveMemoryIsReturnedAfterTheResponse) {
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SKETCHLIFT_ASAN 1  // clang
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(SKETCHLIFT_ASAN)  // gcc, clang
  GTEST_SKIP() << "AddressSanitizer has its own allocator";
#else
  static std::vector<std::unique_ptr<char[]>> pinned;
  std::size_t during = 0;
  EndpointTable t;
  t["/v1/big"] = [&](std::string_view, std::string_view, const api::RequestContext&) {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (std::size_t i = 0; i < (64u << 20) / 4096; ++i) {
      blocks.emplace_back(new char[4096]);
      std::memset(blocks.back().get(), 1, 4096);
    }
    pinned.emplace_back(new char[64]);
    during = resident_bytes();
    return api::Encoded{"{}", "application/json"};
  };
  TestServer server(test_settings(), t);
  auto c = server.client();
  const std::size_t before = resident_bytes();
  auto r = c.Post("/v1/big", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_GT(during, before + (48u << 20));
  // The worker trims after writing; give it a moment past the client's read.
  std::size_t after = resident_bytes();
  for (int i = 0; i < 50 && after > before + (16u << 20); ++i) {
    std::this_thread::sleep_for(20ms);
    after = resident_bytes();
  }
  EXPECT_LT(after, before + (16u << 20))
      << "resident before " << (before >> 20) << " MiB, during " << (during >> 20) << " MiB, after "
      << (after >> 20) << " MiB";
#endif
}

}  // namespace
}  // namespace sketchlift::server::testing
