// server/settings.h — every knob of `sketchlift serve`, in one struct with one parser.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sketchlift::server {

/// Server settings. Each has a flag and an environment variable; the flag wins
/// (docs/design/server.md lists them). Defaults are chosen for one machine serving a
/// handful of designers: solves are CPU-bound, so concurrency follows the cores.
struct Settings {
  std::string host = "127.0.0.1";          ///< --host, SKETCHLIFT_HOST
  int port = 8080;                         ///< --port, SKETCHLIFT_PORT (0: any free port)
  /// --probe-port, SKETCHLIFT_PROBE_PORT: a second listener on --host with its own two
  /// threads that serves only GET /livez, /readyz and /metrics, so orchestrator probes never
  /// wait behind the main port's workers (-1: off, 0: any free port).
  int probe_port = -1;
  std::size_t threads = 0;                 ///< --threads: HTTP worker threads (0: derived, see effective_threads)
  std::size_t max_concurrent_solves = 0;   ///< --max-concurrent-solves (0: hardware cores)
  std::size_t queue_size = 16;             ///< --queue-size: solves allowed to wait for a slot
  std::size_t body_limit = 32u << 20;      ///< --body-limit bytes (32 MiB)
  /// --max-request-memory bytes ("2GiB" works): a request whose estimated peak memory
  /// (api/memory_estimate.h) is above it is refused with 413 (0: derived, see
  /// effective_max_request_memory).
  std::size_t max_request_memory = 0;
  double default_deadline_seconds = 30;    ///< --deadline: compute deadline per request
  double max_deadline_seconds = 300;       ///< --max-deadline: cap for options.max_seconds
  double header_timeout_seconds = 5;       ///< --header-timeout: request line + headers must arrive within this
  std::size_t max_connections = 512;       ///< --max-connections: open client connections (past it the idlest is closed)
  double read_timeout_seconds = 10;        ///< --read-timeout (socket read)
  double write_timeout_seconds = 10;       ///< --write-timeout (socket write)
  int keep_alive_seconds = 5;              ///< --keep-alive-timeout (idle keep-alive connection)
  std::size_t keep_alive_max_requests = 100; ///< --keep-alive-max: requests per connection
  double drain_grace_seconds = 20;         ///< --drain-grace: SIGTERM waits this long before cancelling solves
  int retry_after_seconds = 1;             ///< --retry-after: Retry-After on 503
  bool experimental = false;               ///< --experimental, SKETCHLIFT_EXPERIMENTAL: serve experimental routes
  std::string api_key;                     ///< --api-key, SKETCHLIFT_API_KEY (empty: no auth)
  std::string cors_origins;                ///< --cors-origins, SKETCHLIFT_CORS_ORIGINS ("a,b" or "*")
  std::string log_level = "info";          ///< --log-level: trace debug info warn error off
  std::string openapi_path;                ///< --openapi (empty: SKETCHLIFT_OPENAPI_PATH)

  /// max_concurrent_solves, or the hardware cores when it is 0 (at least 1).
  std::size_t effective_max_concurrent() const;
  /// threads, or when 0 enough for every admitted and queued solve plus 4 spare threads
  /// (so /livez and /metrics still answer and 503s go out at once), at least 8.
  std::size_t effective_threads() const;
  /// max_request_memory, or when 0 three quarters of the machine's memory (the smaller of
  /// physical RAM and the cgroup limit, machine_memory_bytes) shared by the solves that may
  /// run at once: 0.75 * memory / effective_max_concurrent(). docs/design/memory.md.
  std::size_t effective_max_request_memory() const;
  /// The OpenAPI file to serve.
  std::string effective_openapi_path() const;
};

/// Registers every setting as a flag of `command`, bound to `settings`, each with its
/// SKETCHLIFT_* environment variable as fallback (flag > environment > default) and
/// range checks. The one parser of Settings.
void add_settings_options(CLI::App& command, Settings& settings);

/// Memory this process may use: physical RAM, or the cgroup's memory limit (v2
/// memory.max, v1 memory.limit_in_bytes) when that is smaller. 0 when neither is known.
std::size_t machine_memory_bytes();

/// `origins` split at commas, blanks trimmed, empties dropped.
std::vector<std::string> split_origins(const std::string& origins);

}  // namespace sketchlift::server
