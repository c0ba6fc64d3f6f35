#include "core/quad/cycle_boundary.h"

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "core/errors.h"

namespace sketchlift::quad {
namespace {

std::string curve_name(const CurveNetwork& network, int c) {
  const std::string& id = network.curves[static_cast<size_t>(c)].id;
  return "\"" + (id.empty() ? std::to_string(c) : id) + "\"";
}

const Vec3& walk_point(const Curve& curve, bool reversed, size_t k) {
  return reversed ? curve.points[curve.points.size() - 1 - k] : curve.points[k];
}

}  // namespace

double validate_curves(const CurveNetwork& network) {
  if (network.curves.empty()) throw InvalidInput("/curves", "the network has no curves");
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (size_t c = 0; c < network.curves.size(); ++c) {
    const Polyline3& pts = network.curves[c].points;
    const std::string where = "/curves/" + std::to_string(c);
    if (pts.size() < 2) {
      throw InvalidInput(where + "/points", "a curve needs at least 2 points, got " +
                                                std::to_string(pts.size()));
    }
    double length = 0;
    for (size_t p = 0; p < pts.size(); ++p) {
      if (!pts[p].allFinite()) {
        throw InvalidInput(where + "/points/" + std::to_string(p), "coordinate is not finite");
      }
      lo = lo.cwiseMin(pts[p]);
      hi = hi.cwiseMax(pts[p]);
      if (p > 0) length += (pts[p] - pts[p - 1]).norm();
    }
    if (!(length > 0)) throw InvalidInput(where, "curve has zero length (all points coincide)");
  }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0) || !std::isfinite(diagonal)) {
    throw InvalidInput("/curves", "the network's bounding box is degenerate");
  }
  return diagonal;
}

CycleBoundary cycle_boundary(const CurveNetwork& network, int cycle_index,
                             const CycleBoundaryOptions& options) {
  const std::string where = "/cycles/" + std::to_string(cycle_index);
  const Cycle& cycle = network.cycles.at(static_cast<size_t>(cycle_index));
  if (cycle.empty()) throw InvalidInput(where, "cycle has no curves");
  const int n_curves = static_cast<int>(network.curves.size());
  for (size_t s = 0; s < cycle.size(); ++s) {
    if (cycle[s].curve < 0 || cycle[s].curve >= n_curves) {
      throw InvalidInput(where + "/" + std::to_string(s),
                         "unknown curve index " + std::to_string(cycle[s].curve));
    }
  }
  // Every end must meet the next start (the last curve closes onto the first).
  for (size_t s = 0; s < cycle.size(); ++s) {
    const size_t t = (s + 1) % cycle.size();
    const Curve& a = network.curves[static_cast<size_t>(cycle[s].curve)];
    const Curve& b = network.curves[static_cast<size_t>(cycle[t].curve)];
    const Vec3& end = walk_point(a, cycle[s].reversed, a.points.size() - 1);
    const Vec3& start = walk_point(b, cycle[t].reversed, 0);
    const double gap = (end - start).norm();
    if (!(gap <= options.join_tolerance)) {
      std::ostringstream msg;
      msg << "curve " << curve_name(network, cycle[s].curve) << " does not meet curve "
          << curve_name(network, cycle[t].curve) << " (gap " << gap << ")";
      throw InvalidInput(where + "/" + std::to_string(t), msg.str());
    }
  }

  CycleBoundary out;
  for (size_t s = 0; s < cycle.size(); ++s) {
    const Curve& curve = network.curves[static_cast<size_t>(cycle[s].curve)];
    const size_t n = curve.points.size();
    out.step_start.push_back(static_cast<int>(out.points.size()));
    for (size_t k = 0; k + 1 < n; ++k) {
      out.points.push_back(walk_point(curve, cycle[s].reversed, k));
      out.step.push_back(static_cast<int>(s));
      out.curve.push_back(cycle[s].curve);
      out.curve_point.push_back(static_cast<int>(cycle[s].reversed ? n - 1 - k : k));
    }
  }
  const size_t m = out.points.size();
  out.arc.resize(m);
  double s = 0;
  for (size_t k = 0; k < m; ++k) {
    out.arc[k] = s;
    s += (out.points[(k + 1) % m] - out.points[k]).norm();
  }
  out.length = s;
  if (!(out.length > 0)) throw InvalidInput(where, "cycle has zero length");
  return out;
}

bool walks_back_along_itself(const Polyline3& points) {
  const size_t m = points.size();
  if (m < 2) return false;
  const auto key = [](const Vec3& a, const Vec3& b) {
    return std::array<double, 6>{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
  };
  std::set<std::array<double, 6>> steps;
  for (size_t k = 0; k < m; ++k) steps.insert(key(points[k], points[(k + 1) % m]));
  for (size_t k = 0; k < m; ++k)
    if (!steps.count(key(points[(k + 1) % m], points[k]))) return false;
  return true;
}

}  // namespace sketchlift::quad
