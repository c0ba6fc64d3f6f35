// server/metrics.h — the counters behind GET /metrics (Prometheus text format 0.0.4).
#pragma once
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sketchlift::server {

/// Thread-safe request and solver metrics. Route labels are route patterns, never raw
/// paths, so a scan of random URLs cannot grow the label set (unknown paths are "other").
class Metrics {
 public:
  /// Latency histogram bucket upper bounds, seconds.
  static const std::vector<double>& latency_buckets();

  /// One finished HTTP request.
  void record_request(std::string_view route, int status, double seconds);
  /// Wall time of one solver stage (RequestContext::on_stage).
  void add_stage_seconds(std::string_view stage, double seconds);

  /// The exposition text; the gauges are read by the caller from admission control and
  /// the main port's connection loop.
  std::string render(std::size_t in_flight_solves, std::size_t queue_depth,
                     std::size_t open_connections) const;

 private:
  struct Histogram {
    std::vector<std::size_t> counts;  ///< per bucket (not cumulative), plus +Inf
    double sum = 0;
    std::size_t count = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::size_t> requests_;
  std::map<std::string, Histogram> latency_;
  std::map<std::string, double> stage_seconds_;
};

}  // namespace sketchlift::server
