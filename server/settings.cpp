#include "server/settings.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <thread>

namespace sketchlift::server {

std::size_t Settings::effective_max_concurrent() const {
  if (max_concurrent_solves > 0) return max_concurrent_solves;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::size_t Settings::effective_threads() const {
  if (threads > 0) return threads;
  return std::max<std::size_t>(8, effective_max_concurrent() + queue_size + 4);
}

std::size_t Settings::effective_max_request_memory() const {
  if (max_request_memory > 0) return max_request_memory;
  const std::size_t memory = machine_memory_bytes();
  if (memory == 0) return 0;
  return memory / 4 * 3 / effective_max_concurrent();
}

namespace {

/// The first number in `path` (a cgroup limit file), or 0 when absent or "max".
std::size_t read_limit(const char* path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return 0;
  try {
    return static_cast<std::size_t>(std::stoull(text));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

std::size_t machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  std::size_t memory = pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
  for (const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    const std::size_t limit = read_limit(path);
    if (limit > 0 && (memory == 0 || limit < memory)) memory = limit;
  }
  return memory;
}

std::string Settings::effective_openapi_path() const {
  if (!openapi_path.empty()) return openapi_path;
#ifdef SKETCHLIFT_OPENAPI_PATH
  return SKETCHLIFT_OPENAPI_PATH;
#else
  return "openapi.yaml";
#endif
}

void add_settings_options(CLI::App& cmd, Settings& s) {
  const auto positive = CLI::PositiveNumber;
  cmd.add_option("--host", s.host, "address to listen on")
      ->envname("SKETCHLIFT_HOST")->capture_default_str();
  cmd.add_option("--port", s.port, "TCP port (0: any free port)")
      ->envname("SKETCHLIFT_PORT")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd.add_option("--probe-port", s.probe_port,
                 "port of the probe listener (GET /livez /readyz /metrics only; -1: off, 0: any)")
      ->envname("SKETCHLIFT_PROBE_PORT")->check(CLI::Range(-1, 65535))->capture_default_str();
  cmd.add_option("--threads", s.threads, "HTTP worker threads (0: derived from solves + queue)")
      ->envname("SKETCHLIFT_THREADS")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd.add_option("--max-concurrent-solves", s.max_concurrent_solves,
                 "solves running at once (0: hardware cores)")
      ->envname("SKETCHLIFT_MAX_CONCURRENT_SOLVES")->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--queue-size", s.queue_size, "solves waiting for a slot before 503")
      ->envname("SKETCHLIFT_QUEUE_SIZE")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd.add_option("--body-limit", s.body_limit, "largest request body in bytes")
      ->envname("SKETCHLIFT_BODY_LIMIT")->check(positive)->capture_default_str();
  cmd.add_option("--max-request-memory", s.max_request_memory,
                 "refuse (413) a request whose estimated peak memory is above this many bytes; "
                 "suffixes KiB MiB GiB (0: 3/4 of the machine's memory / max concurrent solves)")
      ->envname("SKETCHLIFT_MAX_REQUEST_MEMORY")->transform(CLI::AsSizeValue(false))
      ->capture_default_str();
  cmd.add_option("--deadline", s.default_deadline_seconds,
                 "compute deadline per request in seconds (options.max_seconds may lower it)")
      ->envname("SKETCHLIFT_DEADLINE")->check(positive)->capture_default_str();
  cmd.add_option("--max-deadline", s.max_deadline_seconds,
                 "largest options.max_seconds honoured, in seconds")
      ->envname("SKETCHLIFT_MAX_DEADLINE")->check(positive)->capture_default_str();
  cmd.add_option("--header-timeout", s.header_timeout_seconds,
                 "seconds from a request's first byte until its headers must be complete")
      ->envname("SKETCHLIFT_HEADER_TIMEOUT")->check(positive)->capture_default_str();
  cmd.add_option("--max-connections", s.max_connections,
                 "open client connections; past it the longest-idle one is closed")
      ->envname("SKETCHLIFT_MAX_CONNECTIONS")->check(positive)->capture_default_str();
  cmd.add_option("--read-timeout", s.read_timeout_seconds, "socket read timeout in seconds")
      ->envname("SKETCHLIFT_READ_TIMEOUT")->check(positive)->capture_default_str();
  cmd.add_option("--write-timeout", s.write_timeout_seconds, "socket write timeout in seconds")
      ->envname("SKETCHLIFT_WRITE_TIMEOUT")->check(positive)->capture_default_str();
  cmd.add_option("--keep-alive-timeout", s.keep_alive_seconds,
                 "seconds an idle keep-alive connection is kept")
      ->envname("SKETCHLIFT_KEEP_ALIVE_TIMEOUT")->check(CLI::Range(0, 3600))
      ->capture_default_str();
  cmd.add_option("--keep-alive-max", s.keep_alive_max_requests, "requests per connection")
      ->envname("SKETCHLIFT_KEEP_ALIVE_MAX")->check(positive)->capture_default_str();
  cmd.add_option("--drain-grace", s.drain_grace_seconds,
                 "on SIGTERM, seconds in-flight solves get before they are cancelled")
      ->envname("SKETCHLIFT_DRAIN_GRACE")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd.add_option("--retry-after", s.retry_after_seconds, "Retry-After seconds on 503")
      ->envname("SKETCHLIFT_RETRY_AFTER")->check(CLI::Range(0, 3600))->capture_default_str();
  cmd.add_flag("--experimental", s.experimental,
               "also serve experimental routes (POST /v1/pose-from-gesture)")
      ->envname("SKETCHLIFT_EXPERIMENTAL");
  cmd.add_option("--api-key", s.api_key,
                 "require 'Authorization: Bearer <key>' (not on /livez /readyz /metrics)")
      ->envname("SKETCHLIFT_API_KEY");
  cmd.add_option("--cors-origins", s.cors_origins, "allowed CORS origins, comma-separated, or *")
      ->envname("SKETCHLIFT_CORS_ORIGINS");
  cmd.add_option("--log-level", s.log_level, "trace, debug, info, warn, error or off")
      ->envname("SKETCHLIFT_LOG_LEVEL")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  cmd.add_option("--openapi", s.openapi_path, "OpenAPI file served at /openapi.yaml")
      ->envname("SKETCHLIFT_OPENAPI")->check(CLI::ExistingFile);
}

std::vector<std::string> split_origins(const std::string& origins) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= origins.size()) {
    auto end = origins.find(',', start);
    if (end == std::string::npos) end = origins.size();
    auto item = origins.substr(start, end - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    if (first != std::string::npos) out.push_back(item.substr(first, last - first + 1));
    start = end + 1;
  }
  return out;
}

}  // namespace sketchlift::server
