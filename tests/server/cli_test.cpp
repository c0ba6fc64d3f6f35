// Runs the built `sketchlift quadrangulate` binary on files in a temp directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

const std::string kSquare = R"({"curves": [
  {"id": "top", "points": [[0,0,0],[0.5,0,0],[1,0,0]]},
  {"id": "right", "points": [[1,0,0],[1,0.5,0],[1,1,0]]},
  {"id": "bottom", "points": [[0,1,0],[0.5,1,0],[1,1,0]]},
  {"id": "left", "points": [[0,1,0],[0,0.5,0],[0,0,0]]}],
  "cycles": [["top", "right", "-bottom", "left"]],
  "options": {"edge_length": 0.25}})";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

struct CliRun {
  int exit_code;
  std::string err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = fs::path(SKETCHLIFT_BINARY_DIR) / "server" / "sketchlift";
    ASSERT_TRUE(fs::exists(binary_)) << binary_ << " is not built (ninja sketchlift)";
    dir_ = fs::temp_directory_path() /
           ("sketchlift_cli_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = binary_.string() + " " + args + " 2> " + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
  }

  fs::path binary_;
  fs::path dir_;
};

TEST_F(CliTest, OneInputWritesTheOutputFile) {
  write(dir_ / "in" / "square.json", kSquare);
  const auto out = dir_ / "square.obj";
  const CliRun r = run("quadrangulate " + (dir_ / "in" / "square.json").string() + " -o " +
                    out.string() + " --format obj");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[1/1] square.json ok"), std::string::npos) << r.err;
  const std::string obj = slurp(out);
  EXPECT_NE(obj.find("\nf "), std::string::npos) << obj.substr(0, 200);
}

TEST_F(CliTest, DirectoryRunsEveryInputAndNamesTheFailures) {
  write(dir_ / "in" / "a_square.json", kSquare);
  write(dir_ / "in" / "b_broken.json", "{\"curves\": [");
  write(dir_ / "in" / "c_lines.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nl 1 2 3 4 1\n");
  write(dir_ / "in" / "notes.txt", "ignored");
  const auto out = dir_ / "out";
  const CliRun r = run("quadrangulate " + (dir_ / "in").string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("[1/3] a_square.json ok"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[2/3] b_broken.json failed 400 parse-error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[3/3] c_lines.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b_broken.json: 400 parse-error"), std::string::npos) << r.err;
  EXPECT_NE(slurp(out / "a_square.json").find("\"mesh\""), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "b_broken.json"));
  EXPECT_FALSE(fs::exists(out / "notes.json"));
}

TEST_F(CliTest, MissingInputAndBadFormatAreUsageErrors) {
  const CliRun missing = run("quadrangulate " + (dir_ / "nope.json").string() + " -o " +
                          (dir_ / "x.json").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("nope.json: no such file"), std::string::npos) << missing.err;
  write(dir_ / "in" / "square.json", kSquare);
  const CliRun format = run("quadrangulate " + (dir_ / "in" / "square.json").string() + " -o " +
                         (dir_ / "x.stl").string() + " --format stl");
  EXPECT_NE(format.exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "x.stl"));
}

}  // namespace
