// bench/peak_rss_bench.cpp — peak resident memory per endpoint. Each representative request
// runs through the `sketchlift` CLI (the same endpoint functions as the HTTP routes) in a
// fresh child process; the child's ru_maxrss from wait4 is its peak RSS.
//
// Usage: peak_rss_bench [path/to/sketchlift]   (default: the one in this build tree)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Run {
  int exit_code = -1;
  long max_rss_kib = 0;
  double seconds = 0;
};

/// Runs argv in a child with stdout and stderr sent to /dev/null; waits and reads its rusage.
Run run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  std::fflush(stdout);  // else the child's freopen writes the parent's buffered lines again
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* null = std::freopen("/dev/null", "w", stdout);
    (void)null;
    ::dup2(::fileno(stdout), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Run r;
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.max_rss_kib = usage.ru_maxrss;  // Linux: KiB
  return r;
}

/// A unit square meshed with edge_length h (about 1/h^2 quads).
std::string square_request(double h) {
  return R"({"curves": [
  {"id": "b", "points": [[0,0,0],[1,0,0]]}, {"id": "r", "points": [[1,0,0],[1,1,0]]},
  {"id": "t", "points": [[1,1,0],[0,1,0]]}, {"id": "l", "points": [[0,1,0],[0,0,0]]}],
  "cycles": [["b", "r", "t", "l"]], "options": {"edge_length": )" +
         std::to_string(h) + "}}";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string bin =
      argc > 1 ? argv[1] : (fs::path(SKETCHLIFT_BINARY_DIR) / "server" / "sketchlift").string();
  const fs::path data = SKETCHLIFT_SHARED_DATA;
  const fs::path dir = fs::temp_directory_path() / ("sketchlift_peak_rss_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto in = [&](const char* name) { return (dir / name).string(); };
  std::ofstream(in("square.json")) << square_request(1.0 / 632);  // ~400k quads

  // The drawing and skeleton of build-canvas and pose come from a rig's own contours.
  const Run setup = run_child({bin, "render-contours", (data / "rigs" / "CesiumMan.glb").string(),
                               "--height", "400", "-o", in("man.svg")});
  if (setup.exit_code != 0) {
    std::fprintf(stderr, "render-contours failed (exit %d)\n", setup.exit_code);
    return 1;
  }

  struct Case {
    const char* endpoint;
    const char* request;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases = {
      {"(process baseline)", "sketchlift --help", {bin, "--help"}},
      {"quadrangulate", "torus.obj, glb",
       {bin, "quadrangulate", (data / "networks" / "torus.obj").string(), "-o", in("torus.glb"),
        "--format", "glb"}},
      {"quadrangulate", "unit square, 400k quads, glb",
       {bin, "quadrangulate", in("square.json"), "-o", in("square.glb"), "--format", "glb"}},
      {"build-canvas", "CesiumMan contours, glb",
       {bin, "build-canvas", in("man.svg"), in("man.json"), "-o", in("canvas.glb"), "--format", "glb"}},
      {"pose-from-gesture", "CesiumMan on its contours, glb",
       {bin, "pose", (data / "rigs" / "CesiumMan.glb").string(), in("man.svg"), "-o", in("pose.glb"),
        "--format", "glb"}},
  };
  std::printf("%-20s %-32s %12s %9s %5s\n", "endpoint", "request", "peak_rss_mb", "seconds", "exit");
  int failures = 0;
  for (const Case& c : cases) {
    const Run r = run_child(c.args);
    failures += r.exit_code != 0;
    std::printf("%-20s %-32s %12.1f %9.2f %5d\n", c.endpoint, c.request, r.max_rss_kib / 1024.0,
                r.seconds, r.exit_code);
  }
  fs::remove_all(dir);
  return failures == 0 ? 0 : 1;
}
