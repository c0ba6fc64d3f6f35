// core/quad/matching_cost.cpp — segment pairing cost (thesis 3.2.1).
#include "core/quad/matching_cost.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/polyline_search.h"

namespace sketchlift::quad {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 safe_normalized(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-12 ? Vec3(v / n) : fallback;
}

/// Unit normal of the least-squares plane of `pts`, oriented along `reference`; the
/// reference itself when the points are (nearly) collinear.
Vec3 best_fit_normal(const std::vector<const Polyline3*>& sets, const Vec3& reference) {
  Vec3 mean = Vec3::Zero();
  int count = 0;
  for (const Polyline3* s : sets)
    for (const Vec3& p : *s) { mean += p; ++count; }
  if (count < 3) return reference;
  mean /= count;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Polyline3* s : sets)
    for (const Vec3& p : *s) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(2) > 0) || ev(1) < 1e-6 * ev(2)) return reference;
  Vec3 n = eig.eigenvectors().col(0).normalized();
  if (n.dot(reference) < 0) n = -n;
  // A local plane nearly perpendicular to the loop's own plane is noise (a straight run
  // with a slight bend): keep the loop's normal.
  if (n.dot(reference) < 0.2 && ev(0) > 1e-3 * ev(1)) return reference;
  return n;
}

/// RMS closest-point distance from the affine image of `from` to `to`; `to` is walked
/// backwards so that opposite sides of a cycle correspond end to end.
double affine_residual(const Polyline3& from, const Polyline3& to, const geometry::PointColumns& columns,
                       const geometry::BallRuns& runs) {
  const int m = static_cast<int>(std::min(from.size(), to.size()));
  Eigen::MatrixXd P(m, 3), Q(m, 3);
  for (int k = 0; k < m; ++k) {
    P.row(k) = from[k].transpose();
    Q.row(k) = to[to.size() - 1 - k].transpose();
  }
  const Eigen::RowVector3d pm = P.colwise().mean(), qm = Q.colwise().mean();
  P.rowwise() -= pm;
  Q.rowwise() -= qm;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(P);
  cod.setThreshold(1e-9);
  const Eigen::MatrixXd A = cod.solve(Q);
  const Eigen::MatrixXd T = P * A;
  int hint = static_cast<int>(to.size()) - 2;  // the image of from[0] lies near to's end
  double sum = 0;
  for (int k = 0; k < m; ++k) {
    const Vec3 p = (T.row(k) + qm).transpose();
    const double d = std::sqrt(geometry::polyline_distance_squared(p, to, columns, runs, hint));
    sum += d * d;
  }
  return std::sqrt(sum / m);
}

/// `s.columns` / `s.runs`, or those of `s.samples` in `scratch` when they do not match them.
const geometry::PointColumns& columns_of(const SegmentShape& s, geometry::PointColumns& scratch) {
  if (s.columns.points == static_cast<int>(s.samples.size())) return s.columns;
  scratch = geometry::point_columns(s.samples);
  return scratch;
}

const geometry::BallRuns& runs_of(const SegmentShape& s, geometry::BallRuns& scratch) {
  if (s.runs.points == static_cast<int>(s.samples.size())) return s.runs;
  scratch = geometry::ball_runs(s.samples);
  return scratch;
}

double one_way_deviation(const SegmentShape& i, const Vec3& ti, const SegmentShape& j) {
  const double eps = 1e-9 * std::max(i.length, j.length);
  geometry::PointColumns scratch;
  const geometry::PointColumns& to = columns_of(j, scratch);
  double sum = 0;
  int count = 0;
  for (const Vec3& p : i.samples) {
    const double best = geometry::best_alignment(p, ti, to, eps);
    if (best < -1.5) continue;
    sum += std::acos(std::clamp(best, -1.0, 1.0));
    ++count;
  }
  return count ? sum / count : kPi;
}

/// one_way_deviation(i, ti, j), memoised in `cache`.
double cached_one_way(PairTermCache& cache, const SegmentShape& i, const Vec3& ti, const SegmentShape& j) {
  const std::array<double, 7> key{i.from, i.to, ti.x(), ti.y(), ti.z(), j.from, j.to};
  const auto [it, inserted] = cache.one_way.try_emplace(key, 0.0);
  if (inserted) it->second = one_way_deviation(i, ti, j);
  return it->second;
}

/// t rotated in the plane with normal `plane` to be orthogonal to `t_ref`, on the side of
/// `prefer`.
Vec3 orthogonal_in_plane(const Vec3& plane, const Vec3& t_ref, const Vec3& prefer) {
  Vec3 o = safe_normalized(plane.cross(t_ref), prefer);
  return o.dot(prefer) >= 0 ? o : Vec3(-o);
}

}  // namespace

std::vector<SegmentShape> segment_shapes(const ClosedCurve& curve, const Segmentation& seg,
                                         const MatchingCostOptions& options, PairTermCache* cache) {
  const int n = seg.size();
  const double len = curve.length();
  const Vec3 loop_normal = curve.area_normal();
  std::vector<SegmentShape> shapes(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    SegmentShape& s = shapes[k];
    const double s0 = seg.start(k), s1 = seg.end(k, len);
    if (cache) {
      if (const auto it = cache->shape.find({s0, s1}); it != cache->shape.end()) {
        s = it->second;
        continue;
      }
    }
    s.samples = curve.sample(s0, s1, options.samples);
    s.start = s.samples.front();
    s.end = s.samples.back();
    s.length = s1 - s0;
    s.from = s0;
    s.to = s1;
    s.centre = Vec3::Zero();
    for (const Vec3& p : s.samples) s.centre += p;
    s.centre /= static_cast<double>(s.samples.size());
    s.chord = safe_normalized(s.end - s.start, safe_normalized(s.samples[1] - s.samples[0], Vec3::UnitX()));
    s.columns = geometry::point_columns(s.samples);
    s.runs = geometry::ball_runs(s.samples);
    if (cache) cache->shape.emplace(std::array<double, 2>{s0, s1}, s);
  }
  // A plane is keyed by its three segments' intervals, which name them only from 3 on.
  auto* planes = cache && n >= 3 ? &cache->plane : nullptr;
  for (int k = 0; k < n; ++k) {
    SegmentShape& s = shapes[k];
    const SegmentShape& next = shapes[(k + 1) % n];
    const SegmentShape& prev = shapes[(k + n - 1) % n];
    const std::array<double, 6> key{s.from, s.to, next.from, next.to, prev.from, prev.to};
    if (const auto hit = planes ? planes->find(key) : decltype(planes->end()){}; planes && hit != planes->end()) {
      s.plane_normal = hit->second;
    } else {
      std::vector<const Polyline3*> sets{&s.samples};
      if (n >= 2) sets.push_back(&next.samples);
      if (n >= 3) sets.push_back(&prev.samples);
      s.plane_normal = best_fit_normal(sets, loop_normal);
      if (planes) planes->emplace(key, s.plane_normal);
    }
    const Vec3 f = s.chord - s.chord.dot(s.plane_normal) * s.plane_normal;
    s.normal = safe_normalized(s.plane_normal.cross(f), loop_normal.cross(s.chord).normalized());
  }
  return shapes;
}

double interior_angle(const SegmentShape& a, const SegmentShape& b) {
  const Vec3 n = safe_normalized(a.plane_normal + b.plane_normal, a.plane_normal);
  const double turn = std::atan2(n.dot(a.chord.cross(b.chord)), a.chord.dot(b.chord));
  return kPi - turn;
}

std::vector<Vec3> initial_bridge_directions(const std::vector<SegmentShape>& shapes,
                                            const MatchingCostOptions& options) {
  const int n = static_cast<int>(shapes.size());
  const double max_angle = options.influence_angle_deg * kPi / 180;
  std::vector<Vec3> t(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const SegmentShape& s = shapes[i];
    const SegmentShape& prev = shapes[(i + n - 1) % n];
    const SegmentShape& next = shapes[(i + 1) % n];
    Vec3 sum = Vec3::Zero();
    if (n >= 2) {
      if (options.influence_length * prev.length > s.length && interior_angle(prev, s) <= max_angle)
        sum += -prev.chord;
      if (options.influence_length * next.length > s.length && interior_angle(s, next) <= max_angle)
        sum += next.chord;
    }
    t[i] = safe_normalized(sum, s.normal);
  }
  return t;
}

std::vector<Vec3> update_bridge_directions(const std::vector<SegmentShape>& shapes,
                                           const std::vector<Vec3>& directions,
                                           const std::vector<int>& partner,
                                           const Eigen::MatrixXd& cost,
                                           const MatchingCostOptions& options) {
  const int n = static_cast<int>(shapes.size());
  std::vector<Vec3> t = directions;
  auto dominant = [&](int i) {
    return partner[i] >= 0 && cost(i, partner[i]) < options.dominant_cost;
  };
  for (int i = 0; i < n; ++i) {
    const int j = partner[i];
    if (!dominant(i) || j < i) continue;
    const Vec3 avg = safe_normalized(directions[i] - directions[j], directions[i]);
    t[i] = avg;
    t[j] = -avg;
  }
  const double lo = options.influence_angle_deg * kPi / 180;
  const double hi = 2 * kPi - lo;
  for (int i = 0; i < n; ++i) {
    if (dominant(i) || n < 3) continue;
    const int prev = (i + n - 1) % n, next = (i + 1) % n;
    int m = -1;
    for (int c : {prev, next}) {
      if (!dominant(c)) continue;
      if (m < 0 || cost(c, partner[c]) < cost(m, partner[m])) m = c;
    }
    if (m < 0) continue;
    const double corner = m == prev ? interior_angle(shapes[prev], shapes[i])
                                    : interior_angle(shapes[i], shapes[next]);
    if (corner < lo)
      t[i] = orthogonal_in_plane(shapes[i].plane_normal, t[m], shapes[i].normal);
    else if (corner <= hi)
      t[i] = t[m];
  }
  return t;
}

double bridge_curvature(const SegmentShape& i, const Vec3& ti, const SegmentShape& j,
                        const Vec3& tj) {
  return std::max(one_way_deviation(i, ti, j), one_way_deviation(j, tj, i));
}

double segment_similarity(const SegmentShape& i, const SegmentShape& j, double diameter,
                          const MatchingCostOptions& options) {
  const double d = diameter > 0 ? diameter : 1;
  const double dl = std::fabs(i.length - j.length) / d;
  geometry::BallRuns si, sj;
  geometry::PointColumns ci, cj;
  const double L = 0.5 * (affine_residual(i.samples, j.samples, columns_of(j, cj), runs_of(j, sj)) +
                          affine_residual(j.samples, i.samples, columns_of(i, ci), runs_of(i, si))) / d;
  const double sigma2 = options.sigma * options.sigma;
  return 0.5 * dl + 0.5 * (1 - std::exp(-L * L / sigma2));
}

Eigen::MatrixXd matching_costs(const std::vector<SegmentShape>& shapes,
                               const std::vector<Vec3>& directions, double diameter,
                               const MatchingCostOptions& options, PairTermCache* cache) {
  const int n = static_cast<int>(shapes.size());
  const double d = diameter > 0 ? diameter : 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3& ti = directions[i];
      const Vec3& tj = directions[j];
      double b = 0;
      const std::array<double, 10> bkey{shapes[i].from, shapes[i].to, shapes[j].from, shapes[j].to,
                                        ti.x(), ti.y(), ti.z(), tj.x(), tj.y(), tj.z()};
      if (auto hit = cache ? cache->bridge.find(bkey) : decltype(cache->bridge.end()){};
          cache && hit != cache->bridge.end()) {
        b = hit->second;
      } else if (cache) {
        b = std::max(cached_one_way(*cache, shapes[i], ti, shapes[j]), cached_one_way(*cache, shapes[j], tj, shapes[i]));
        cache->bridge.emplace(bkey, b);
      } else {
        b = bridge_curvature(shapes[i], ti, shapes[j], tj);
      }
      double rest = 0;
      const std::array<double, 4> key{shapes[i].from, shapes[i].to, shapes[j].from, shapes[j].to};
      if (auto hit = cache ? cache->rest.find(key) : decltype(cache->rest.end()){};
          cache && hit != cache->rest.end()) {
        rest = hit->second;
      } else {
        const double s = segment_similarity(shapes[i], shapes[j], diameter, options);
        const double dist = (shapes[i].centre - shapes[j].centre).norm() / d;
        rest = options.similarity_weight * s + options.distance_weight * dist;
        if (cache) cache->rest.emplace(key, rest);
      }
      c(i, j) = c(j, i) = options.bridge_weight * b + rest;
    }
  return c;
}

}  // namespace sketchlift::quad
