#include "server/metrics.h"

#include <cstdio>
#include <sstream>

namespace sketchlift::server {
namespace {

// Prometheus label values escape backslash, double quote and newline.
std::string label(std::string_view value) {
  std::string out;
  for (char c : value) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

const std::vector<double>& Metrics::latency_buckets() {
  static const std::vector<double> buckets{0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5,
                                           1,     2.5,  5,     10,   30,  60,  120};
  return buckets;
}

void Metrics::record_request(std::string_view route, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{std::string(route), status}];
  auto& h = latency_[std::string(route)];
  const auto& bounds = latency_buckets();
  if (h.counts.empty()) h.counts.assign(bounds.size() + 1, 0);
  std::size_t i = 0;
  while (i < bounds.size() && seconds > bounds[i]) ++i;
  ++h.counts[i];
  h.sum += seconds;
  ++h.count;
}

void Metrics::add_stage_seconds(std::string_view stage, double seconds) {
  std::lock_guard lock(mutex_);
  stage_seconds_[std::string(stage)] += seconds;
}

std::string Metrics::render(std::size_t in_flight_solves, std::size_t queue_depth,
                            std::size_t open_connections) const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "# HELP sketchlift_requests_total HTTP requests by route and status.\n"
         "# TYPE sketchlift_requests_total counter\n";
  for (const auto& [key, count] : requests_)
    out << "sketchlift_requests_total{route=\"" << label(key.first) << "\",status=\""
        << key.second << "\"} " << count << '\n';

  out << "# HELP sketchlift_request_duration_seconds HTTP request latency by route.\n"
         "# TYPE sketchlift_request_duration_seconds histogram\n";
  const auto& bounds = latency_buckets();
  for (const auto& [route, h] : latency_) {
    const auto r = label(route);
    std::size_t cumulative = 0;
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      cumulative += h.counts[i];
      out << "sketchlift_request_duration_seconds_bucket{route=\"" << r << "\",le=\""
          << number(bounds[i]) << "\"} " << cumulative << '\n';
    }
    out << "sketchlift_request_duration_seconds_bucket{route=\"" << r << "\",le=\"+Inf\"} "
        << h.count << '\n';
    out << "sketchlift_request_duration_seconds_sum{route=\"" << r << "\"} " << number(h.sum)
        << '\n';
    out << "sketchlift_request_duration_seconds_count{route=\"" << r << "\"} " << h.count
        << '\n';
  }

  out << "# HELP sketchlift_in_flight_solves Solves running now.\n"
         "# TYPE sketchlift_in_flight_solves gauge\n"
      << "sketchlift_in_flight_solves " << in_flight_solves << '\n';
  out << "# HELP sketchlift_queue_depth Solves waiting for a slot.\n"
         "# TYPE sketchlift_queue_depth gauge\n"
      << "sketchlift_queue_depth " << queue_depth << '\n';
  out << "# HELP sketchlift_open_connections Client connections open on the main port.\n"
         "# TYPE sketchlift_open_connections gauge\n"
      << "sketchlift_open_connections " << open_connections << '\n';

  out << "# HELP sketchlift_solver_seconds_total Solver wall time by stage.\n"
         "# TYPE sketchlift_solver_seconds_total counter\n";
  for (const auto& [stage, seconds] : stage_seconds_)
    out << "sketchlift_solver_seconds_total{stage=\"" << label(stage) << "\"} "
        << number(seconds) << '\n';
  return out.str();
}

}  // namespace sketchlift::server
