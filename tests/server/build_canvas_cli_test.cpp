// tests/server/build_canvas_cli_test.cpp — `sketchlift build-canvas` takes exactly what
// `sketchlift render-contours` writes: a rig's drawing is rebuilt in one line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int run(const std::string& args) {
  const std::string cmd = (fs::path(SKETCHLIFT_BINARY_DIR) / "server" / "sketchlift").string() + " " + args;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BuildCanvasCli, RebuildsWhatRenderContoursWrites) {
  const fs::path dir = fs::temp_directory_path() / "sketchlift_build_canvas_cli_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string rig = std::string(SKETCHLIFT_SHARED_DATA) + "/rigs/RiggedSimple.glb";
  ASSERT_EQ(run("render-contours " + rig + " --view 90,0,0 -o " + (dir / "simple.svg").string() + " 2>/dev/null"), 0);
  ASSERT_TRUE(fs::exists(dir / "simple.json"));
  ASSERT_EQ(run("build-canvas " + (dir / "simple.svg").string() + " " + (dir / "simple.json").string() + " -o " +
                (dir / "canvas.json").string() + " --ring-vertices 12 2>" + (dir / "err.txt").string()),
            0)
      << slurp(dir / "err.txt");
  const nlohmann::json canvas = nlohmann::json::parse(slurp(dir / "canvas.json"));
  const nlohmann::json skeleton = nlohmann::json::parse(slurp(dir / "simple.json"));
  EXPECT_EQ(canvas["skin"]["joints"].size(), skeleton["joints"].size());
  EXPECT_GT(canvas["mesh"]["faces"].size(), 50u);
  ASSERT_EQ(run("build-canvas " + (dir / "simple.svg").string() + " " + (dir / "simple.json").string() + " -o " +
                (dir / "canvas.glb").string() + " --format glb --ring-vertices 12 2>/dev/null"),
            0);
  EXPECT_EQ(slurp(dir / "canvas.glb").substr(0, 4), "glTF");
  // A skeleton file without joints is refused with a message, not a crash.
  std::ofstream(dir / "empty.json") << "{}";
  EXPECT_EQ(run("build-canvas " + (dir / "simple.svg").string() + " " + (dir / "empty.json").string() +
                " -o " + (dir / "x.json").string() + " 2>/dev/null"),
            2);
  fs::remove_all(dir);
}

}  // namespace
