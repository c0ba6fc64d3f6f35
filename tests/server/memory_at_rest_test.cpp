// Runs the built `sketchlift serve` as a child process, sends it concurrent large GLB
// quadrangulations over HTTP and reads its resident memory from /proc before and after.
#include <httplib.h>
#undef _res

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

/// A unit square; edge_length 1/632 gives about 400k quads (a 19 MB GLB answer).
const std::string kLargeSquare = R"({"curves": [
  {"id": "b", "points": [[0,0,0],[1,0,0]]}, {"id": "r", "points": [[1,0,0],[1,1,0]]},
  {"id": "t", "points": [[1,1,0],[0,1,0]]}, {"id": "l", "points": [[0,1,0],[0,0,0]]}],
  "cycles": [["b", "r", "t", "l"]], "options": {"edge_length": 0.00158, "max_seconds": 120}})";

/// A port that was free a moment ago.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

/// A field of /proc/<pid>/status in KiB (VmRSS, VmHWM), or -1.
long status_kib(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = -1;
  while (in >> key) {
    if (key == field + ":") {
      in >> value;
      return value;
    }
    in.ignore(1 << 16, '\n');
  }
  return -1;
}

class Child {
 public:
  Child(const fs::path& binary, int port) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string p = std::to_string(port);
      ::execl(binary.c_str(), binary.c_str(), "serve", "--port", p.c_str(), "--max-concurrent-solves", "4",
              "--log-level", "off", static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
};

TEST(MemoryAtRest, ConcurrentLargeGlbAnswersAreReturnedToTheOs) {
  const fs::path binary = fs::path(SKETCHLIFT_BINARY_DIR) / "server" / "sketchlift";
  ASSERT_TRUE(fs::exists(binary)) << binary << " is not built (ninja sketchlift)";
  const int port = free_port();
  Child server(binary, port);
  ASSERT_GT(server.pid(), 0);

  httplib::Client probe("127.0.0.1", port);
  bool up = false;
  for (int i = 0; i < 100 && !up; ++i) {
    const auto r = probe.Get("/livez");
    up = r && r->status == 200;
    if (!up) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(up) << "the server did not answer /livez";
  const long baseline = status_kib(server.pid(), "VmRSS");
  ASSERT_GT(baseline, 0);

  constexpr int kRequests = 4;
  std::vector<int> status(kRequests, 0);
  std::vector<std::size_t> bytes(kRequests, 0);
  std::vector<std::thread> clients;
  for (int i = 0; i < kRequests; ++i)
    clients.emplace_back([&, i] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(120);
      const auto r = c.Post("/v1/quadrangulate?format=glb", kLargeSquare, "application/json");
      if (!r) return;
      status[i] = r->status;
      bytes[i] = r->body.size();
    });
  for (auto& t : clients) t.join();
  for (int i = 0; i < kRequests; ++i) {
    EXPECT_EQ(status[i], 200) << "request " << i;
    EXPECT_GT(bytes[i], 15'000'000u) << "request " << i;  // measured: 19,264,272 bytes
  }

  // The solves really were large (measured peak: 420-490 MB for the four), and what is
  // resident once they are answered is near the idle server's (measured: 14 MB idle, 28 MB
  // after; without fixed malloc thresholds 68-165 MB).
  const long peak = status_kib(server.pid(), "VmHWM");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const long at_rest = status_kib(server.pid(), "VmRSS");
  std::cout << "[ rss ] idle " << baseline / 1024 << " MiB, peak " << peak / 1024 << " MiB, at rest "
            << at_rest / 1024 << " MiB\n";
  EXPECT_GT(peak - baseline, 200 * 1024);
  EXPECT_LT(at_rest - baseline, 32 * 1024);
}

}  // namespace
