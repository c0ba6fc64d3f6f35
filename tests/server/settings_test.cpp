// server/settings.h: flag > environment > default, range checks, derived values.
#include "server/settings.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace sketchlift::server {
namespace {

Settings parse(std::vector<std::string> args) {
  CLI::App app;
  Settings s;
  add_settings_options(app, s);
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector last-first
  app.parse(args);
  return s;
}

TEST(SettingsTest, DefaultsWithoutFlagsOrEnvironment) {
  const Settings s = parse({});
  EXPECT_EQ(s.host, "127.0.0.1");
  EXPECT_EQ(s.port, 8080);
  EXPECT_EQ(s.body_limit, 32u * 1024 * 1024);
  EXPECT_EQ(s.default_deadline_seconds, 30);
  EXPECT_TRUE(s.api_key.empty());
  EXPECT_GE(s.effective_max_concurrent(), 1u);
  EXPECT_EQ(s.effective_threads(), std::max<std::size_t>(8, s.effective_max_concurrent() + 16 + 4));
}

TEST(SettingsTest, EnvironmentFillsInAndFlagWins) {
  ::setenv("SKETCHLIFT_PORT", "9999", 1);
  ::setenv("SKETCHLIFT_API_KEY", "from-env", 1);
  ::setenv("SKETCHLIFT_QUEUE_SIZE", "3", 1);
  const Settings env_only = parse({});
  EXPECT_EQ(env_only.port, 9999);
  EXPECT_EQ(env_only.api_key, "from-env");
  EXPECT_EQ(env_only.queue_size, 3u);
  const Settings flag = parse({"--port", "1234", "--api-key", "from-flag"});
  EXPECT_EQ(flag.port, 1234);
  EXPECT_EQ(flag.api_key, "from-flag");
  EXPECT_EQ(flag.queue_size, 3u);
  ::unsetenv("SKETCHLIFT_PORT");
  ::unsetenv("SKETCHLIFT_API_KEY");
  ::unsetenv("SKETCHLIFT_QUEUE_SIZE");
}

TEST(SettingsTest, OutOfRangeValuesAreRejected) {
  EXPECT_THROW(parse({"--port", "70000"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--deadline", "0"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--log-level", "loud"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--body-limit", "-5"}), CLI::ParseError);
}

TEST(SettingsTest, ExplicitConcurrencyAndThreads) {
  const Settings s = parse({"--max-concurrent-solves", "3", "--queue-size", "0", "--threads", "5"});
  EXPECT_EQ(s.effective_max_concurrent(), 3u);
  EXPECT_EQ(s.effective_threads(), 5u);
  const Settings derived = parse({"--max-concurrent-solves", "6", "--queue-size", "10"});
  EXPECT_EQ(derived.effective_threads(), 20u);
}

TEST(SettingsTest, MaxRequestMemoryTakesSizeSuffixes) {
  EXPECT_EQ(parse({}).max_request_memory, 0u);  // derived from the machine
  EXPECT_EQ(parse({"--max-request-memory", "2GiB"}).max_request_memory, 2ull << 30);
  EXPECT_EQ(parse({"--max-request-memory", "512MB"}).max_request_memory, 512ull << 20);
  EXPECT_EQ(parse({"--max-request-memory", "1000000"}).max_request_memory, 1000000u);
  ::setenv("SKETCHLIFT_MAX_REQUEST_MEMORY", "3GiB", 1);
  EXPECT_EQ(parse({}).max_request_memory, 3ull << 30);
  ::unsetenv("SKETCHLIFT_MAX_REQUEST_MEMORY");
}

TEST(SettingsTest, SplitOriginsTrimsAndDropsEmpties) {
  EXPECT_EQ(split_origins(" https://a.example , https://b.example,,"),
            (std::vector<std::string>{"https://a.example", "https://b.example"}));
  EXPECT_EQ(split_origins("*"), (std::vector<std::string>{"*"}));
  EXPECT_TRUE(split_origins("").empty());
}

TEST(SettingsTest, ProbePortHeaderDeadlineAndConnectionCap) {
  const Settings defaults = parse({});
  EXPECT_EQ(defaults.probe_port, -1);
  EXPECT_EQ(defaults.header_timeout_seconds, 5);
  EXPECT_EQ(defaults.max_connections, 512u);
  ::setenv("SKETCHLIFT_PROBE_PORT", "8081", 1);
  ::setenv("SKETCHLIFT_MAX_CONNECTIONS", "64", 1);
  const Settings env = parse({"--header-timeout", "2.5"});
  ::unsetenv("SKETCHLIFT_PROBE_PORT");
  ::unsetenv("SKETCHLIFT_MAX_CONNECTIONS");
  EXPECT_EQ(env.probe_port, 8081);
  EXPECT_EQ(env.max_connections, 64u);
  EXPECT_EQ(env.header_timeout_seconds, 2.5);
  EXPECT_EQ(parse({"--probe-port", "0"}).probe_port, 0);
  EXPECT_THROW(parse({"--probe-port", "-2"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--header-timeout", "0"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--max-connections", "0"}), CLI::ValidationError);
}

}  // namespace
}  // namespace sketchlift::server
