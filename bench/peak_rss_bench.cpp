// bench/peak_rss_bench.cpp — peak resident memory per endpoint. Each representative request
// runs through the `sketchlift` CLI (the same endpoint functions as the HTTP routes) in a
// fresh child process; the child's ru_maxrss from wait4 is its peak RSS. Beside it: the
// request's memory estimate (api/memory_estimate.h) and its ratio to the peak over the
// idle process (`--help`), the number docs/design/memory.md calibrates.
//
// Usage: peak_rss_bench [path/to/sketchlift]   (default: the one in this build tree)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "api/canvas_request.h"
#include "api/curves_request.h"
#include "api/gltf_writer.h"
#include "api/memory_estimate.h"

namespace {

namespace fs = std::filesystem;
namespace api = sketchlift::api;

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

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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
  std::ofstream(in("square1m.json")) << square_request(1.0 / 1000);  // 1M quads

  // The drawing and skeleton of build-canvas and pose come from a rig's own contours.
  const Run setup = run_child({bin, "render-contours", (data / "rigs" / "CesiumMan.glb").string(),
                               "--height", "400", "-o", in("man.svg")});
  if (setup.exit_code != 0) {
    std::fprintf(stderr, "render-contours failed (exit %d)\n", setup.exit_code);
    return 1;
  }

  using api::OutputFormat;
  // The estimates read the requests as the endpoints do (the CLI builds the same bodies).
  const auto quad_json = [&](const char* file, OutputFormat f) {
    return api::estimate_quadrangulate_memory(api::parse_curves_request(read_file(in(file)), {}), f).bytes;
  };
  const auto quad_obj = [&](const fs::path& file, OutputFormat f) {
    return api::estimate_quadrangulate_memory(api::parse_curves_obj(read_file(file.string()), {}), f).bytes;
  };
  const auto canvas = [&](int ring_vertices, OutputFormat f) {
    nlohmann::json body;
    body["drawing"]["svg"] = read_file(in("man.svg"));
    body["skeleton"]["joints"] = nlohmann::json::parse(read_file(in("man.json")))["joints"];
    body["options"]["ring_vertices"] = ring_vertices;
    return api::estimate_canvas_memory(api::parse_canvas_request(body.dump(), {}), f).bytes;
  };
  const auto pose = [&](const fs::path& rig, OutputFormat f) {
    nlohmann::json body;
    body["rig"]["glb_base64"] = api::base64_encode(read_file(rig.string()));
    body["drawing"]["svg"] = read_file(in("man.svg"));
    const api::PoseRequest r = api::parse_pose_request(body.dump(), "application/json", {});
    return api::estimate_pose_memory(r, api::read_rig_nodes(r.rig_bytes, r.rig_is_glb, {}), f).bytes;
  };
  const fs::path man = data / "rigs" / "CesiumMan.glb";
  const fs::path torus = data / "networks" / "torus.obj";

  struct Case {
    const char* endpoint;
    const char* request;
    std::vector<std::string> args;
    std::function<double()> estimate;  ///< bytes; empty for the baseline
  };
  const std::string sq = in("square.json"), sq1m = in("square1m.json");
  const std::vector<Case> cases = {
      {"(process baseline)", "sketchlift --help", {bin, "--help"}, {}},
      {"quadrangulate", "torus.obj, glb",
       {bin, "quadrangulate", torus.string(), "-o", in("torus.glb"), "--format", "glb"},
       [&] { return quad_obj(torus, OutputFormat::glb); }},
      {"quadrangulate", "unit square, 400k quads, json",
       {bin, "quadrangulate", sq, "-o", in("square_out.json"), "--format", "json"},
       [&] { return quad_json("square.json", OutputFormat::json); }},
      {"quadrangulate", "unit square, 400k quads, glb",
       {bin, "quadrangulate", sq, "-o", in("square.glb"), "--format", "glb"},
       [&] { return quad_json("square.json", OutputFormat::glb); }},
      {"quadrangulate", "unit square, 1M quads, glb",
       {bin, "quadrangulate", sq1m, "-o", in("square1m.glb"), "--format", "glb"},
       [&] { return quad_json("square1m.json", OutputFormat::glb); }},
      {"quadrangulate", "unit square, 1M quads, gltf",
       {bin, "quadrangulate", sq1m, "-o", in("square1m.gltf"), "--format", "gltf"},
       [&] { return quad_json("square1m.json", OutputFormat::gltf); }},
      {"build-canvas", "CesiumMan contours, rv 8, glb",
       {bin, "build-canvas", in("man.svg"), in("man.json"), "-o", in("canvas8.glb"), "--format", "glb",
        "--ring-vertices", "8"},
       [&] { return canvas(8, OutputFormat::glb); }},
      {"build-canvas", "CesiumMan contours, glb",
       {bin, "build-canvas", in("man.svg"), in("man.json"), "-o", in("canvas.glb"), "--format", "glb"},
       [&] { return canvas(30, OutputFormat::glb); }},
      {"pose-from-gesture", "CesiumMan on its contours, glb",
       {bin, "pose", man.string(), in("man.svg"), "-o", in("pose.glb"), "--format", "glb"},
       [&] { return pose(man, OutputFormat::glb); }},
  };
  std::printf("%-20s %-32s %12s %9s %5s %12s %7s\n", "endpoint", "request", "peak_rss_mb", "seconds", "exit",
              "estimate_mb", "ratio");
  int failures = 0;
  double baseline_mb = 0;
  for (const Case& c : cases) {
    const Run r = run_child(c.args);
    failures += r.exit_code != 0;
    const double peak_mb = r.max_rss_kib / 1024.0;
    if (!c.estimate) {
      baseline_mb = peak_mb;
      std::printf("%-20s %-32s %12.1f %9.2f %5d\n", c.endpoint, c.request, peak_mb, r.seconds, r.exit_code);
      continue;
    }
    // The estimate counts what a solve adds to the idle process.
    const double estimate_mb = c.estimate() / 1048576.0;
    std::printf("%-20s %-32s %12.1f %9.2f %5d %12.1f %7.2f\n", c.endpoint, c.request, peak_mb, r.seconds,
                r.exit_code, estimate_mb, estimate_mb / std::max(1.0, peak_mb - baseline_mb));
  }
  fs::remove_all(dir);
  return failures == 0 ? 0 : 1;
}
