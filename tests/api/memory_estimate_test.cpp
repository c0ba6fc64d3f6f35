// api/memory_estimate.h: known answers of the model, and the estimate against the measured
// peak RSS of the very endpoint call (in a forked child, see measured_peak_bytes).
#include "api/memory_estimate.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>

#include "api/errors.h"
#include "api/pose_from_gesture_endpoint.h"
#include "api/quadrangulate_endpoint.h"
#include "tests/api/gesture_requests.h"
#include "tests/api/rig_files.h"

namespace sketchlift::api {
namespace {

namespace fs = std::filesystem;

/// The stated accuracy of the model (docs/design/memory.md): the estimate lies within this
/// factor of the measured peak, either way.
constexpr double kFactor = 2.0;

std::string square_json(double h, const std::string& extra = "") {
  std::ostringstream s;
  s << R"({"curves": [{"id": "b", "points": [[0,0,0],[1,0,0]]}, {"id": "r", "points": [[1,0,0],[1,1,0]]},
  {"id": "t", "points": [[1,1,0],[0,1,0]]}, {"id": "l", "points": [[0,1,0],[0,0,0]]}])"
    << extra << R"(, "options": {"edge_length": )" << h << "}}";
  return s.str();
}

/// A field of /proc/self/status in bytes (VmRSS, VmHWM).
double status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  long kib = -1;
  while (in >> key) {
    if (key == field + ":") {
      in >> kib;
      break;
    }
    in.ignore(1 << 16, '\n');
  }
  return kib * 1024.0;
}

/// Peak bytes `work` adds to this process, measured in a forked child: it first returns its
/// free heap to the OS (malloc_trim) and resets its high-water mark (clear_refs 5), so that
/// the peak (VmHWM) over the resident size at that point is the work's own. -1 on failure.
double measured_peak_bytes(const std::function<void()>& work) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
    const double start = status_bytes("VmRSS");
    double peak = -1;
    try {
      work();
      peak = status_bytes("VmHWM") - start;
    } catch (...) {
    }
    const ssize_t n = ::write(fds[1], &peak, sizeof peak);
    ::_exit(n == sizeof peak ? 0 : 1);
  }
  ::close(fds[1]);
  double peak = -1;
  const ssize_t n = pid > 0 ? ::read(fds[0], &peak, sizeof peak) : 0;
  ::close(fds[0]);
  int status = 0;
  if (pid > 0) ::waitpid(pid, &status, 0);
  return n == sizeof peak ? peak : -1;
}

TEST(MemoryEstimateTest, ListedSquareCycleCountsTheQuadsOfItsDisc) {
  const CurvesRequest r = parse_curves_request(square_json(0.01, R"(, "cycles": [["b", "r", "t", "l"]])"), {});
  const double quads = 16.0 / (4 * std::numbers::pi * 1e-4);  // perimeter 4, h 0.01: 12,732
  const MemoryEstimate glb = estimate_quadrangulate_memory(r, OutputFormat::glb);
  EXPECT_NEAR(glb.bytes, 8e6 + 320 * quads, 1.0);
  EXPECT_EQ(glb.pointer, "/options/edge_length");
  EXPECT_NE(glb.driver.find("1.27e+04 quads"), std::string::npos) << glb.driver;
  EXPECT_NEAR(estimate_quadrangulate_memory(r, OutputFormat::json).bytes, 8e6 + 200 * quads, 1.0);
  EXPECT_NEAR(estimate_quadrangulate_memory(r, OutputFormat::gltf).bytes, 8e6 + 500 * quads, 1.0);
}

TEST(MemoryEstimateTest, FoundCyclesOfOneLoopAreOneFace) {
  // No cycles listed: four curves, four junctions, one component -> one face of perimeter 4.
  const CurvesRequest found = parse_curves_request(square_json(0.01), {});
  const CurvesRequest listed = parse_curves_request(square_json(0.01, R"(, "cycles": [["b", "r", "t", "l"]])"), {});
  EXPECT_NEAR(estimate_quadrangulate_memory(found, OutputFormat::glb).bytes,
              estimate_quadrangulate_memory(listed, OutputFormat::glb).bytes, 1.0);
}

TEST(MemoryEstimateTest, FoundCyclesOfTwoSquaresSharingAnEdgeAreTwoFaces) {
  // 7 curves, 6 junctions, 1 component: rank 2; total length 7, each face 2 * 7 / 2 = 7.
  const std::string body = R"({"curves": [
    {"id": "a", "points": [[0,0,0],[1,0,0]]}, {"id": "b", "points": [[1,0,0],[2,0,0]]},
    {"id": "c", "points": [[2,0,0],[2,1,0]]}, {"id": "d", "points": [[2,1,0],[1,1,0]]},
    {"id": "e", "points": [[1,1,0],[0,1,0]]}, {"id": "f", "points": [[0,1,0],[0,0,0]]},
    {"id": "m", "points": [[1,0,0],[1,1,0]]}], "options": {"edge_length": 0.1}})";
  const CurvesRequest r = parse_curves_request(body, {});
  const double quads = 2 * 49.0 / (4 * std::numbers::pi * 0.01);
  EXPECT_NEAR(estimate_quadrangulate_memory(r, OutputFormat::json).bytes, 8e6 + 200 * quads, 1.0);
}

TEST(MemoryEstimateTest, OverTheLimitIsTooLargeAtTheDrivingField) {
  const CurvesRequest r = parse_curves_request(square_json(0.001), {});
  const MemoryEstimate e = estimate_quadrangulate_memory(r, OutputFormat::glb);
  EXPECT_NO_THROW(check_request_memory(e, 0));  // 0: no limit
  EXPECT_NO_THROW(check_request_memory(e, static_cast<std::size_t>(e.bytes) + 1));
  try {
    check_request_memory(e, 64u << 20);
    FAIL() << "expected TooLarge";
  } catch (const TooLarge& error) {
    ASSERT_EQ(error.where().size(), 1u);
    EXPECT_EQ(error.where()[0].pointer, "/options/edge_length");
    EXPECT_NE(std::string(error.what()).find("--max-request-memory"), std::string::npos) << error.what();
  }
}

TEST(MemoryEstimateTest, QuadrangulateEstimateIsWithinTheFactorOfTheMeasuredPeak) {
  // 300k quads, a size whose peak (60..100 MB) dwarfs the noise of the allocator.
  const std::string body = square_json(1.0 / 548, R"(, "cycles": [["b", "r", "t", "l"]])");
  const CurvesRequest request = parse_curves_request(body, {});
  for (const OutputFormat format : {OutputFormat::json, OutputFormat::glb, OutputFormat::gltf}) {
    const double estimate = estimate_quadrangulate_memory(request, format).bytes;
    RequestContext context;
    context.format = format;
    const double peak = measured_peak_bytes([&] { quadrangulate_endpoint(body, "application/json", context); });
    ASSERT_GT(peak, 0) << "the solve failed";
    std::cout << "[ memory ] quadrangulate " << std::string(media_type(format)) << ": estimate "
              << estimate / 1e6 << " MB, measured peak " << peak / 1e6 << " MB\n";
    EXPECT_LE(estimate, kFactor * peak);
    EXPECT_GE(estimate, peak / kFactor);
  }
}

TEST(MemoryEstimateTest, PoseEstimateIsWithinTheFactorOfTheMeasuredPeak) {
  // RiggedFigure drawn standing from its front (tests/api/gesture_requests.h).
  const std::string glb = testing::shared_rig_bytes("RiggedFigure.glb");
  const testing::DrawnPose drawn = testing::drawn_pose(testing::shared_rig("RiggedFigure.glb"), "standing");
  const std::string body = testing::pose_request(glb, drawn.svg).dump();
  const PoseRequest request = parse_pose_request(body, "application/json", {});
  const GltfRigNodes nodes = read_rig_nodes(request.rig_bytes, request.rig_is_glb, {});
  const MemoryEstimate e = estimate_pose_memory(request, nodes, OutputFormat::json);
  EXPECT_EQ(e.pointer, "/drawing");
  const double peak = measured_peak_bytes([&] { pose_from_gesture_endpoint(body, "application/json", {}); });
  ASSERT_GT(peak, 0) << "the solve failed";
  std::cout << "[ memory ] pose-from-gesture: estimate " << e.bytes / 1e6 << " MB, measured peak " << peak / 1e6
            << " MB\n";
  EXPECT_LE(e.bytes, kFactor * peak);
  EXPECT_GE(e.bytes, peak / kFactor);
}

}  // namespace
}  // namespace sketchlift::api
