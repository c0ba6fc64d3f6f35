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

  /// Runs `sketchlift args`, or the shell command `args` itself when with_binary is false.
  CliRun run(const std::string& args, bool with_binary = true) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = (with_binary ? binary_.string() + " " : "") + args + " 2> " + err.string();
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

// --shard i/n takes the inputs at positions k % n == i; the shards together run each input
// exactly once, and outputs keep the names of the whole batch.
TEST_F(CliTest, ShardsSplitTheBatchRoundRobinAndCoverItOnce) {
  for (const char* name : {"a", "b", "c", "d", "e"}) write(dir_ / "in" / (std::string(name) + ".json"), kSquare);
  const auto out = dir_ / "out";
  const CliRun one = run("quadrangulate " + (dir_ / "in").string() + " -o " + out.string() +
                         " --shard 1/2");
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(one.err.find("shard 1/2: 2 of 5 inputs"), std::string::npos) << one.err;
  EXPECT_NE(one.err.find("[1/2] b.json ok"), std::string::npos) << one.err;
  EXPECT_NE(one.err.find("[2/2] d.json ok"), std::string::npos) << one.err;
  EXPECT_TRUE(fs::exists(out / "b.json") && fs::exists(out / "d.json"));
  EXPECT_FALSE(fs::exists(out / "a.json") || fs::exists(out / "c.json") || fs::exists(out / "e.json"));
  const CliRun zero = run("quadrangulate " + (dir_ / "in").string() + " -o " + out.string() +
                          " --shard 0/2");
  EXPECT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_NE(zero.err.find("shard 0/2: 3 of 5 inputs"), std::string::npos) << zero.err;
  for (const char* name : {"a", "b", "c", "d", "e"})
    EXPECT_TRUE(fs::exists(out / (std::string(name) + ".json"))) << name;
}

// In a Kubernetes indexed Job, JOB_COMPLETION_INDEX of JOB_COMPLETIONS picks the shard; a
// failure in it still gives exit code 1 and names the input; an empty shard succeeds.
TEST_F(CliTest, ShardDefaultsFromTheIndexedJobEnvironment) {
  write(dir_ / "in" / "a.json", kSquare);
  write(dir_ / "in" / "b.json", kSquare);
  write(dir_ / "in" / "c_broken.json", "{\"curves\": [");
  const auto out = dir_ / "out";
  const std::string args = "quadrangulate " + (dir_ / "in").string() + " -o " + out.string();
  const CliRun third = run("JOB_COMPLETION_INDEX=2 JOB_COMPLETIONS=3 " + binary_.string() + " " + args, false);
  EXPECT_EQ(third.exit_code, 1) << third.err;
  EXPECT_NE(third.err.find("shard 2/3: 1 of 3 inputs"), std::string::npos) << third.err;
  EXPECT_NE(third.err.find("[1/1] c_broken.json failed 400 parse-error"), std::string::npos) << third.err;
  EXPECT_FALSE(fs::exists(out / "a.json"));
  const CliRun flag_wins = run("JOB_COMPLETION_INDEX=2 JOB_COMPLETIONS=3 " + binary_.string() + " " +
                               args + " --shard 0/3", false);
  EXPECT_EQ(flag_wins.exit_code, 0) << flag_wins.err;
  EXPECT_TRUE(fs::exists(out / "a.json"));
  const CliRun empty = run("JOB_COMPLETION_INDEX=4 JOB_COMPLETIONS=5 " + binary_.string() + " " + args, false);
  EXPECT_EQ(empty.exit_code, 0) << empty.err;
  EXPECT_NE(empty.err.find("shard 4/5: 0 of 3 inputs"), std::string::npos) << empty.err;
}

TEST_F(CliTest, MalformedShardIsAUsageError) {
  write(dir_ / "in" / "a.json", kSquare);
  const std::string args = "quadrangulate " + (dir_ / "in").string() + " -o " + (dir_ / "out").string();
  for (const char* shard : {"3/3", "1/0", "x/2", "1", "1/2/3", "1/x"}) {
    const CliRun r = run(args + " --shard " + shard);
    EXPECT_EQ(r.exit_code, 2) << shard << ": " << r.err;
    EXPECT_NE(r.err.find("error: shard"), std::string::npos) << shard << ": " << r.err;
  }
  const CliRun env = run("JOB_COMPLETION_INDEX=1 JOB_COMPLETIONS=many " + binary_.string() + " " + args, false);
  EXPECT_EQ(env.exit_code, 2) << env.err;
  EXPECT_NE(env.err.find("JOB_COMPLETION_INDEX/JOB_COMPLETIONS"), std::string::npos) << env.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
