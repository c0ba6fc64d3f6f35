#include "core/quad/find_cycles.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/quad/overtraced_strokes.h"
#include "core/union_find.h"

namespace sketchlift::quad {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// A face whose perimeter exceeds this many diagonals of its bounding box winds round part
/// of the network (a U-shaped face measures about 4.2): no designer draws it as one face.
constexpr double kMaxWinding = 5.0;

/// A cell of a uniform grid, hashed.
struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

// ---------------------------------------------------------------------------------------
// Scale of the network.

struct Scale {
  double diagonal = 0;   ///< bounding-box diagonal
  double spacing = 0;    ///< median distance between consecutive samples
  double tolerance = 0;  ///< snapping distance
};

Scale network_scale(const CurveNetwork& network, const FindCyclesOptions& options) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  std::vector<double> lengths;
  for (const Curve& c : network.curves) {
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      lo = lo.cwiseMin(c.points[i]);
      hi = hi.cwiseMax(c.points[i]);
      if (i > 0) {
        const double l = (c.points[i] - c.points[i - 1]).norm();
        if (l > 0) lengths.push_back(l);
      }
    }
  }
  Scale s;
  s.diagonal = (hi - lo).norm();
  if (!std::isfinite(s.diagonal) || s.diagonal <= 0 || lengths.empty())
    throw InvalidInput("/curves", "the curves have no extent (all points coincide)");
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  s.spacing = lengths[lengths.size() / 2];
  if (options.snap_tolerance > 0) {
    s.tolerance = options.snap_tolerance;
  } else {
    // 2x the median spacing catches sketched crossings (they pass within half a spacing)
    // and ends drawn onto another stroke; clamped to [0.2%, 2%] of the diagonal so coarse
    // networks (a square of 2-point curves) and dense ones both get a sane distance.
    s.tolerance = std::clamp(2 * s.spacing, 0.002 * s.diagonal, 0.02 * s.diagonal);
  }
  return s;
}

// ---------------------------------------------------------------------------------------
// Contacts: places where two curves (or one curve with itself) come within the tolerance.

struct Segment {
  int curve;
  int index;     ///< index of its first sample
  double s0;     ///< arclength at that sample
};

/// Closest points of segments p0p1 and q0q1: returns {distance, t on p, u on q}.
std::tuple<double, double, double> segment_distance(const Vec3& p0, const Vec3& p1,
                                                    const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double t = 0, u = 0;
  if (a <= 1e-300 && e <= 1e-300) return {r.norm(), 0.0, 0.0};
  if (a <= 1e-300) {
    u = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      t = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      t = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      u = (b * t + f) / e;
      if (u < 0) {
        u = 0;
        t = std::clamp(-c / a, 0.0, 1.0);
      } else if (u > 1) {
        u = 1;
        t = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {(p0 + t * d1 - (q0 + u * d2)).norm(), t, u};
}

struct Contact {
  double distance;
  int a, b;        ///< curves (a <= b)
  double sa, sb;   ///< arclengths on a and b
  Vec3 point;      ///< midpoint of the closest points
};

struct CurveInfo {
  std::vector<double> arclength;  ///< per point
  double length = 0;
  bool closed = false;
};

double along_separation(const CurveInfo& c, double s1, double s2) {
  const double d = std::abs(s1 - s2);
  return c.closed ? std::min(d, c.length - d) : d;
}

std::vector<Contact> find_contacts(const CurveNetwork& net, const std::vector<CurveInfo>& info,
                                   const Scale& scale, const Deadline& deadline) {
  const double tol = scale.tolerance;
  // Contacts are found on each curve thinned to steps of a quarter tolerance (every
  // sample of a coarse curve): a grid cell then holds a bounded number of segments of one
  // curve however dense its sampling, so the cost is linear in the curves' length over the
  // tolerance, and never above their number of samples.
  const double step = 0.25 * tol;
  std::vector<Segment> segs;
  std::vector<std::array<int, 2>> seg_points;  // sample indices of each coarse segment's ends
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    const auto& arc = info[c].arclength;
    int last = 0;
    for (std::size_t i = 1; i < arc.size(); ++i) {
      if (arc[i] - arc[last] < step && i + 1 < arc.size()) continue;
      segs.push_back({static_cast<int>(c), last, arc[last]});
      seg_points.push_back({last, static_cast<int>(i)});
      last = static_cast<int>(i);
    }
  }

  // Uniform grid over segment boxes (grown by the tolerance).
  const double cell = tol;
  auto key = [cell](const Vec3& p) {
    return CellKey{static_cast<long long>(std::floor(p.x() / cell)), static_cast<long long>(std::floor(p.y() / cell)),
                   static_cast<long long>(std::floor(p.z() / cell))};
  };
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  std::vector<int> big;  // segments spanning too many cells: tested against everything
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const auto& pts = net.curves[segs[k].curve].points;
    const Vec3 p = pts[seg_points[k][0]], q = pts[seg_points[k][1]];
    const auto lo = key(p.cwiseMin(q) - Vec3::Constant(tol));
    const auto hi = key(p.cwiseMax(q) + Vec3::Constant(tol));
    const long long cells = (hi.x - lo.x + 1) * (hi.y - lo.y + 1) * (hi.z - lo.z + 1);
    if (cells > 512) {
      big.push_back(static_cast<int>(k));
      continue;
    }
    for (long long x = lo.x; x <= hi.x; ++x)
      for (long long y = lo.y; y <= hi.y; ++y)
        for (long long z = lo.z; z <= hi.z; ++z) grid[{x, y, z}].push_back(static_cast<int>(k));
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [cellkey, members] : grid)
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t j = i + 1; j < members.size(); ++j) pairs.emplace_back(members[i], members[j]);
  for (int k : big)
    for (std::size_t j = 0; j < segs.size(); ++j)
      if (static_cast<int>(j) != k) pairs.emplace_back(std::min<int>(k, j), std::max<int>(k, j));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  deadline.check("cycles");

  std::vector<Contact> candidates;
  for (std::size_t n = 0; n < pairs.size(); ++n) {
    if (n % 4096 == 0) deadline.check("cycles");
    const Segment& s = segs[pairs[n].first];
    const Segment& t = segs[pairs[n].second];
    const auto& P = net.curves[s.curve].points;
    const auto& Q = net.curves[t.curve].points;
    const auto [i0, i1] = seg_points[pairs[n].first];
    const auto [j0, j1] = seg_points[pairs[n].second];
    const auto [d, tp, uq] = segment_distance(P[i0], P[i1], Q[j0], Q[j1]);
    if (d >= tol) continue;
    const double sa = s.s0 + tp * (info[s.curve].arclength[i1] - s.s0);
    const double sb = t.s0 + uq * (info[t.curve].arclength[j1] - t.s0);
    // A curve is near itself around every point; only far-apart stretches count.
    if (s.curve == t.curve && along_separation(info[s.curve], sa, sb) < 4 * tol) continue;
    const Vec3 pa = P[i0] + tp * (P[i1] - P[i0]);
    const Vec3 pb = Q[j0] + uq * (Q[j1] - Q[j0]);
    Contact c{d, s.curve, t.curve, sa, sb, 0.5 * (pa + pb)};
    if (c.a > c.b || (c.a == c.b && c.sa > c.sb)) {
      std::swap(c.a, c.b);
      std::swap(c.sa, c.sb);
    }
    candidates.push_back(c);
  }
  // Keep the closest contact of each near-approach: suppress others of the same curve pair
  // within 3 tolerances along both curves.
  std::sort(candidates.begin(), candidates.end(), [](const Contact& x, const Contact& y) {
    return std::tie(x.distance, x.a, x.b, x.sa, x.sb) < std::tie(y.distance, y.a, y.b, y.sa, y.sb);
  });
  std::map<std::pair<int, int>, std::vector<int>> kept_by_pair;
  std::vector<Contact> kept;
  for (const Contact& c : candidates) {
    auto& list = kept_by_pair[{c.a, c.b}];
    bool suppressed = false;
    for (int k : list) {
      const Contact& o = kept[k];
      if (along_separation(info[c.a], c.sa, o.sa) < 3 * tol &&
          along_separation(info[c.b], c.sb, o.sb) < 3 * tol)
        suppressed = true;
    }
    if (suppressed) continue;
    list.push_back(static_cast<int>(kept.size()));
    kept.push_back(c);
  }
  return kept;
}

// ---------------------------------------------------------------------------------------
// The graph: junction nodes and curve-piece edges.

struct Edge {
  int from, to;        ///< nodes
  Polyline3 points;    ///< from node position to `to` node position
  int source;          ///< index of the input curve
  int piece;           ///< 1-based piece number along the source curve
  int pieces;          ///< pieces the source curve was cut into
  double length = 0;
  bool alive = true;
};

struct Node {
  Vec3 position;
  Vec3 normal = Vec3::Zero();
  bool has_normal = false;
};

/// Unit direction leaving an edge end: towards the point at distance `reach` along the edge.
Vec3 end_tangent(const Edge& e, int end, double reach) {
  const auto& p = e.points;
  const int n = static_cast<int>(p.size());
  const Vec3 origin = end == 0 ? p.front() : p.back();
  double walked = 0;
  Vec3 target = end == 0 ? p.back() : p.front();
  for (int k = 1; k < n; ++k) {
    const Vec3& a = end == 0 ? p[k - 1] : p[n - k];
    const Vec3& b = end == 0 ? p[k] : p[n - 1 - k];
    walked += (b - a).norm();
    if (walked >= reach) {
      target = b;
      break;
    }
  }
  Vec3 t = target - origin;
  if (t.norm() <= 0) t = (end == 0 ? p[1] - p[0] : p[n - 2] - p[n - 1]);
  return t.normalized();
}

/// `n` carried along the edge from end `end` to the other end by the rotation-minimising
/// (parallel) transport of the polyline's tangent.
Vec3 transport(const Edge& e, int end, Vec3 n) {
  const auto& p = e.points;
  const int m = static_cast<int>(p.size());
  Vec3 prev = Vec3::Zero();
  for (int k = 1; k < m; ++k) {
    const Vec3 d = end == 0 ? p[k] - p[k - 1] : p[m - 1 - k] - p[m - k];
    if (d.norm() <= 0) continue;
    const Vec3 t = d.normalized();
    if (prev.norm() > 0) n = Eigen::Quaterniond::FromTwoVectors(prev, t) * n;
    prev = t;
  }
  return n;
}

double polyline_length(const Polyline3& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

/// Width of a closed loop of points: resampled at `samples` equal arc-length steps, the
/// median over its samples p of the distance to the nearest sample q "across" the loop
/// (their separation along the loop exceeds 1.5 x their distance, so q is not p's
/// neighbour along a smooth or cornered stretch). About the width of a strip, the side of
/// a square; infinite when no sample has anything across. O(samples^2).
double loop_width(const Polyline3& input, int samples, const Deadline& deadline) {
  const std::size_t m = input.size();
  std::vector<double> in_arc(m + 1, 0);
  for (std::size_t k = 0; k < m; ++k) in_arc[k + 1] = in_arc[k] + (input[(k + 1) % m] - input[k]).norm();
  const double len = in_arc[m];
  if (m < 2 || !(len > 0)) return 0;
  Polyline3 loop;
  std::size_t seg = 0;
  for (int i = 0; i < samples; ++i) {
    const double s = len * i / samples;
    while (seg + 1 < m && in_arc[seg + 1] <= s) ++seg;
    const double l = in_arc[seg + 1] - in_arc[seg];
    const double t = l > 0 ? (s - in_arc[seg]) / l : 0;
    loop.push_back((1 - t) * input[seg] + t * input[(seg + 1) % m]);
  }
  const std::size_t n = loop.size();
  const double step = len / samples;
  std::vector<double> across;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 64 == 0) deadline.check("cycles");
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      const double d = (loop[i] - loop[j]).norm();
      if (d >= best) continue;
      const double a = step * static_cast<double>(i > j ? i - j : j - i);
      if (std::min(a, len - a) > 1.5 * d) best = d;
    }
    if (std::isfinite(best)) across.push_back(best);
  }
  if (across.empty()) return std::numeric_limits<double>::infinity();
  std::nth_element(across.begin(), across.begin() + static_cast<std::ptrdiff_t>(across.size() / 2), across.end());
  return across[across.size() / 2];
}

// ---------------------------------------------------------------------------------------
// Stage 0: gaps. A sketched stroke often stops short of the curve it was aimed at.

/// Distance from p to the polyline pieces of curve `c` next to its point i, and the
/// closest point.
std::pair<double, Vec3> near_point_of(const Polyline3& pts, std::size_t i, const Vec3& p) {
  std::pair<double, Vec3> best{(pts[i] - p).norm(), pts[i]};
  for (std::size_t j : {i == 0 ? i : i - 1, i}) {
    if (j + 1 >= pts.size()) continue;
    const Vec3 a = pts[j], d = pts[j + 1] - pts[j];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    const Vec3 x = a + t * d;
    if ((x - p).norm() < best.first) best = {(x - p).norm(), x};
  }
  return best;
}

/// Extends every curve end that nothing passes within the tolerance by a straight piece to
/// the closest point of the network within `max_gap` tolerances that lies ahead of it (less
/// than 75 degrees off its end tangent). Far stretches of its own curve count. One hashed
/// grid of points with cells of the search radius: O(points). Returns how many ends moved.
int close_gaps(CurveNetwork& net, const std::vector<CurveInfo>& info, const Scale& scale, double max_gap) {
  const double tol = scale.tolerance, radius = max_gap * tol;
  if (radius <= tol) return 0;
  auto key = [radius](const Vec3& p) {
    return CellKey{static_cast<long long>(std::floor(p.x() / radius)), static_cast<long long>(std::floor(p.y() / radius)),
                   static_cast<long long>(std::floor(p.z() / radius))};
  };
  std::unordered_map<CellKey, std::vector<std::pair<int, int>>, CellHash> grid;
  for (std::size_t c = 0; c < net.curves.size(); ++c)
    for (std::size_t i = 0; i < net.curves[c].points.size(); ++i)
      grid[key(net.curves[c].points[i])].push_back({static_cast<int>(c), static_cast<int>(i)});
  std::vector<std::pair<int, Vec3>> extend;  // (2 * curve + end, target)
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    if (info[c].closed) continue;
    const auto& pts = net.curves[c].points;
    for (int end = 0; end < 2; ++end) {
      const Vec3 p = end == 0 ? pts.front() : pts.back();
      const double s_end = end == 0 ? 0.0 : info[c].length;
      const Edge piece{0, 0, end == 0 ? pts : Polyline3(pts.rbegin(), pts.rend()), 0, 0, 0};
      const Vec3 ahead = -end_tangent(piece, 0, std::min(3 * tol, info[c].length / 3));
      double nearest = std::numeric_limits<double>::infinity(), best = nearest;
      Vec3 target = p;
      const CellKey k = key(p);
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
            if (it == grid.end()) continue;
            for (const auto& [c2, i] : it->second) {
              if (c2 == static_cast<int>(c) && along_separation(info[c], s_end, info[c].arclength[i]) < 4 * tol) continue;
              const auto [d, x] = near_point_of(net.curves[c2].points, static_cast<std::size_t>(i), p);
              nearest = std::min(nearest, d);
              if (d < best && d < radius && (x - p).dot(ahead) > std::cos(75 * kPi / 180) * d) {
                best = d;
                target = x;
              }
            }
          }
      if (nearest >= tol && std::isfinite(best)) extend.push_back({static_cast<int>(2 * c + end), target});
    }
  }
  for (const auto& [code, target] : extend) {
    auto& pts = net.curves[code / 2].points;
    if (code % 2 == 0) pts.insert(pts.begin(), target);
    else pts.push_back(target);
  }
  return static_cast<int>(extend.size());
}

// ---------------------------------------------------------------------------------------
// Stage 1: junctions. Curve ends and contacts become events; events within the tolerance
// are one junction node.

struct Event {
  int curve;
  double s;      ///< arclength on the curve
  Vec3 point;    ///< where the junction should be
  bool is_end;
};

struct Junctions {
  std::vector<Event> events;
  std::size_t end_events = 0;    ///< events[0 .. end_events) are curve ends (2 per curve)
  std::vector<Node> nodes;
  std::vector<int> event_node;   ///< per event
};

std::vector<CurveInfo> curve_infos(const CurveNetwork& network, double tol) {
  std::vector<CurveInfo> info(network.curves.size());
  for (std::size_t c = 0; c < network.curves.size(); ++c) {
    const auto& p = network.curves[c].points;
    info[c].arclength.resize(p.size(), 0);
    for (std::size_t i = 1; i < p.size(); ++i)
      info[c].arclength[i] = info[c].arclength[i - 1] + (p[i] - p[i - 1]).norm();
    info[c].length = info[c].arclength.back();
    info[c].closed = (p.front() - p.back()).norm() < tol && info[c].length > 4 * tol;
  }
  return info;
}

/// Joins events closer than `tol` (a grid of tolerance-sized cells, each cell against its
/// 26 neighbours).
void unite_close_events(const std::vector<Event>& events, double tol, UnionFind& uf) {
  std::map<std::array<long long, 3>, std::vector<int>> grid;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Vec3& p = events[i].point;
    grid[{static_cast<long long>(std::floor(p.x() / tol)), static_cast<long long>(std::floor(p.y() / tol)),
          static_cast<long long>(std::floor(p.z() / tol))}]
        .push_back(static_cast<int>(i));
  }
  for (const auto& [k, members] : grid)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (int i : members)
            for (int j : it->second)
              if (i < j && (events[i].point - events[j].point).norm() < tol) uf.unite(i, j);
        }
}

/// Junction nodes: one per cluster of events, at the mean of its contact points (or of its
/// curve ends when it has no contact: then the ends are the junction).
Junctions find_junctions(const CurveNetwork& network, const std::vector<CurveInfo>& info,
                         const Scale& scale, const Deadline& deadline) {
  Junctions j;
  for (std::size_t c = 0; c < network.curves.size(); ++c) {
    const auto& p = network.curves[c].points;
    j.events.push_back({static_cast<int>(c), 0.0, p.front(), true});
    j.events.push_back({static_cast<int>(c), info[c].length, p.back(), true});
  }
  j.end_events = j.events.size();
  const auto contacts = find_contacts(network, info, scale, deadline);
  UnionFind uf(j.end_events + 2 * contacts.size());
  for (const Contact& k : contacts) {
    const int i = static_cast<int>(j.events.size());
    j.events.push_back({k.a, k.sa, k.point, false});
    j.events.push_back({k.b, k.sb, k.point, false});
    uf.unite(i, i + 1);
  }
  unite_close_events(j.events, scale.tolerance, uf);
  deadline.check("cycles");

  std::map<int, std::pair<Vec3, int>> sum_contact, sum_end;
  for (std::size_t i = 0; i < j.events.size(); ++i) {
    const int r = uf.find(static_cast<int>(i));
    auto& acc = j.events[i].is_end ? sum_end[r] : sum_contact[r];
    if (acc.second == 0) acc.first = Vec3::Zero();
    acc.first += j.events[i].point;
    ++acc.second;
  }
  std::map<int, int> node_of_root;
  j.event_node.resize(j.events.size());
  for (std::size_t i = 0; i < j.events.size(); ++i) {
    const int r = uf.find(static_cast<int>(i));
    auto [it, fresh] = node_of_root.emplace(r, static_cast<int>(j.nodes.size()));
    if (fresh) {
      const auto c = sum_contact.find(r);
      const auto& acc = c != sum_contact.end() ? c->second : sum_end[r];
      j.nodes.push_back({acc.first / acc.second});
    }
    j.event_node[i] = it->second;
  }
  return j;
}

// ---------------------------------------------------------------------------------------
// Stage 2: edges. Every curve is cut at its events; dangling chains are removed.

/// The pieces of curve `c` between consecutive events (`ev` sorted along it); a piece
/// between two events of one junction shorter than 4 tolerances is absorbed.
std::vector<Edge> cut_curve(const CurveNetwork& network, const std::vector<CurveInfo>& info,
                            const Junctions& j, const Scale& scale, std::size_t c,
                            const std::vector<int>& ev) {
  const double tol = scale.tolerance;
  const auto& pts = network.curves[c].points;
  const auto& arc = info[c].arclength;
  std::vector<Edge> pieces;
  int piece_no = 0;
  for (std::size_t k = 0; k + 1 < ev.size(); ++k) {
    const Event& e0 = j.events[ev[k]];
    const Event& e1 = j.events[ev[k + 1]];
    const int n0 = j.event_node[ev[k]], n1 = j.event_node[ev[k + 1]];
    const double len = e1.s - e0.s;
    if (len <= 0) continue;
    if (n0 == n1 && len < 4 * tol) continue;  // a tiny loop inside one junction
    Edge edge{n0, n1, {j.nodes[n0].position}, static_cast<int>(c), 0, 0};
    const double keep_off = 0.25 * scale.spacing;
    const auto first = std::upper_bound(arc.begin(), arc.end(), e0.s) - arc.begin();
    for (std::size_t i = static_cast<std::size_t>(first); i < pts.size() && arc[i] < e1.s; ++i) {
      if ((pts[i] - j.nodes[n0].position).norm() < keep_off ||
          (pts[i] - j.nodes[n1].position).norm() < keep_off)
        continue;
      edge.points.push_back(pts[i]);
    }
    edge.points.push_back(j.nodes[n1].position);
    if (n0 == n1 && edge.points.size() < 4) continue;  // a loop needs some body
    edge.length = polyline_length(edge.points);
    edge.piece = ++piece_no;
    pieces.push_back(std::move(edge));
  }
  for (Edge& e : pieces) e.pieces = piece_no;
  return pieces;
}

std::vector<Edge> cut_curves(const CurveNetwork& network, const std::vector<CurveInfo>& info,
                             const Junctions& j, const Scale& scale) {
  std::vector<std::vector<int>> by_curve(network.curves.size());
  for (std::size_t i = 0; i < j.events.size(); ++i) by_curve[j.events[i].curve].push_back(static_cast<int>(i));
  std::vector<Edge> edges;
  for (std::size_t c = 0; c < network.curves.size(); ++c) {
    auto& ev = by_curve[c];
    std::sort(ev.begin(), ev.end(), [&](int x, int y) {
      return std::tie(j.events[x].s, x) < std::tie(j.events[y].s, y);
    });
    for (Edge& e : cut_curve(network, info, j, scale, c, ev)) edges.push_back(std::move(e));
  }
  return edges;
}

/// Kills the edges of dangling chains (edges at a node of degree 1, repeatedly) with a
/// queue of degree-1 nodes: O(edges). Returns how many died.
int drop_dangling(std::vector<Edge>& edges, std::size_t n_nodes) {
  std::vector<std::vector<int>> at(n_nodes);
  std::vector<int> degree(n_nodes, 0);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    at[edges[i].from].push_back(static_cast<int>(i));
    at[edges[i].to].push_back(static_cast<int>(i));
    ++degree[edges[i].from];
    ++degree[edges[i].to];
  }
  std::vector<int> queue;
  for (std::size_t v = 0; v < n_nodes; ++v)
    if (degree[v] == 1) queue.push_back(static_cast<int>(v));
  int dropped = 0;
  while (!queue.empty()) {
    const int v = queue.back();
    queue.pop_back();
    for (int i : at[v]) {
      Edge& e = edges[i];
      if (!e.alive) continue;
      e.alive = false;
      ++dropped;
      for (int w : {e.from, e.to})
        if (--degree[w] == 1) queue.push_back(w);
    }
  }
  return dropped;
}

// ---------------------------------------------------------------------------------------
// Stage 3: a rotation system. Each node gets a normal (oriented consistently by parallel
// transport) and its edge ends ordered counter-clockwise about it.

using End = std::pair<int, int>;  ///< (edge, 0 = its `from` end, 1 = its `to` end)

struct Graph {
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<std::vector<End>> incident;  ///< per node, counter-clockwise about its normal
  double reach = 0;                        ///< arclength over which end tangents are taken

  Vec3 tangent(End end) const {
    return end_tangent(edges[end.first], end.second, std::min(reach, edges[end.first].length / 3));
  }
  int other(End end) const { return end.second == 0 ? edges[end.first].to : edges[end.first].from; }
};

/// Node normals from the tangents of their edge ends: a smooth joint of two ends, the
/// normal of their plane (left unset when nearly straight); a flat junction, the normal of
/// the tangents' plane; a corner whose tangents spread in 3D (a cube corner), their cone axis.
void estimate_normals(Graph& g) {
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    const auto& inc = g.incident[v];
    if (inc.size() < 2) continue;
    if (inc.size() == 2) {
      const Vec3 n = g.tangent(inc[0]).cross(g.tangent(inc[1]));
      if (n.norm() > std::sin(10 * kPi / 180)) {
        g.nodes[v].normal = n.normalized();
        g.nodes[v].has_normal = true;
      }
      continue;
    }
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Vec3 mean = Vec3::Zero();
    for (const auto& end : inc) {
      const Vec3 t = g.tangent(end);
      m += t * t.transpose();
      mean += t;
    }
    mean /= static_cast<double>(inc.size());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
    const Eigen::Vector3d lambda = eig.eigenvalues();
    if (lambda[0] < 0.3 * lambda[1] || mean.norm() < 0.3)
      g.nodes[v].normal = eig.eigenvectors().col(0).normalized();
    else
      g.nodes[v].normal = mean.normalized();
    g.nodes[v].has_normal = true;
  }
}

/// The nodes of the connected component of `start` (sorted), marked in `component`.
std::vector<int> component_of(const Graph& g, int start, int id, std::vector<int>& component) {
  std::vector<int> members{start};
  component[start] = id;
  for (std::size_t q = 0; q < members.size(); ++q)
    for (const End& end : g.incident[members[q]]) {
      const int w = g.other(end);
      if (component[w] < 0) {
        component[w] = id;
        members.push_back(w);
      }
    }
  std::sort(members.begin(), members.end());
  return members;
}

/// Orients the normals of one component: grown from a seed by parallel transport, each step
/// along the edge whose carried normal is most nearly parallel (either sign) to the normal
/// estimated at its far end (ties: the shortest), then flipped as a whole to face outward
/// (away from the component's centre; a flat component faces the axis its mean normal leans
/// on most). A carried normal nearly perpendicular to the estimate (a straight edge into a
/// crease junction, whose normal is a bisector) says little about its sign, so such nodes
/// are reached through a more telling edge where there is one. Prim's order: O(E log E).
void orient_component(Graph& g, const std::vector<int>& members, double diagonal) {
  int seed = -1;
  for (int v : members)
    if (g.nodes[v].has_normal) {
      seed = v;
      break;
    }
  if (seed < 0) {  // a single loop of smooth joints: its vector area gives the normal
    seed = members.front();
    Vec3 area = Vec3::Zero();
    for (int v : members)
      for (const auto& [ei, end] : g.incident[v]) {
        if (end != 0) continue;
        const auto& p = g.edges[ei].points;
        for (std::size_t i = 1; i < p.size(); ++i) area += p[i - 1].cross(p[i]);
      }
    g.nodes[seed].normal = area.norm() > 0 ? area.normalized() : Vec3::UnitZ();
    g.nodes[seed].has_normal = true;
  }
  std::vector<char> done(g.nodes.size(), 0);
  // (-agreement, length, edge, from-node): the most confident step first, then the shortest.
  using Item = std::tuple<double, double, int, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto push_edges = [&](int v) {
    done[v] = 1;
    for (const auto& [ei, end] : g.incident[v]) {
      const Edge& e = g.edges[ei];
      const Node& to = g.nodes[end == 0 ? e.to : e.from];
      const double agreement = to.has_normal ? std::abs(transport(e, end, g.nodes[v].normal).dot(to.normal)) : 1.0;
      queue.emplace(-agreement, e.length, ei, v);
    }
  };
  push_edges(seed);
  while (!queue.empty()) {
    const auto [agreement, len, ei, from] = queue.top();
    queue.pop();
    const Edge& e = g.edges[ei];
    const int end = e.from == from ? 0 : 1;
    const int to = end == 0 ? e.to : e.from;
    if (done[to]) continue;
    const Vec3 carried = transport(e, end, g.nodes[from].normal);
    Node& n = g.nodes[to];
    if (n.has_normal) {
      if (carried.dot(n.normal) < 0) n.normal = -n.normal;
    } else {
      n.normal = carried.normalized();
      n.has_normal = true;
    }
    push_edges(to);
  }
  Vec3 centre = Vec3::Zero(), mean = Vec3::Zero();
  for (int v : members) centre += g.nodes[v].position;
  centre /= static_cast<double>(members.size());
  double outward = 0;
  for (int v : members) {
    outward += g.nodes[v].normal.dot(g.nodes[v].position - centre);
    mean += g.nodes[v].normal;
  }
  bool flip = false;
  if (std::abs(outward) > 1e-6 * diagonal * static_cast<double>(members.size())) {
    flip = outward < 0;
  } else {
    int axis = 0;
    mean.cwiseAbs().maxCoeff(&axis);
    flip = mean[axis] < 0;
  }
  if (flip)
    for (int v : members) g.nodes[v].normal = -g.nodes[v].normal;
}

/// Sorts every node's edge ends counter-clockwise about its normal.
void sort_rotation(Graph& g) {
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    auto& inc = g.incident[v];
    if (inc.size() < 2) continue;
    const Vec3 n = g.nodes[v].normal;
    Vec3 e1 = n.unitOrthogonal();
    const Vec3 t0 = g.tangent(inc[0]) - n * n.dot(g.tangent(inc[0]));
    if (t0.norm() > 1e-9) e1 = t0.normalized();
    const Vec3 e2 = n.cross(e1);
    std::vector<std::pair<double, End>> keyed;
    for (const auto& end : inc) {
      const Vec3 t = g.tangent(end);
      double a = std::atan2(t.dot(e2), t.dot(e1));
      if (a < 0) a += 2 * kPi;
      keyed.push_back({a, end});
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < inc.size(); ++i) inc[i] = keyed[i].second;
  }
}

Graph rotation_system(const Junctions& j, std::vector<Edge> edges, const Scale& scale) {
  Graph g{j.nodes, std::move(edges), {}, 3 * scale.tolerance};
  g.incident.resize(g.nodes.size());
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    if (!g.edges[i].alive) continue;
    g.incident[g.edges[i].from].push_back({static_cast<int>(i), 0});
    g.incident[g.edges[i].to].push_back({static_cast<int>(i), 1});
  }
  estimate_normals(g);
  std::vector<int> component(g.nodes.size(), -1);
  int components = 0;
  for (std::size_t start = 0; start < g.nodes.size(); ++start) {
    if (component[start] >= 0 || g.incident[start].empty()) continue;
    orient_component(g, component_of(g, static_cast<int>(start), components++, component), scale.diagonal);
  }
  sort_rotation(g);
  return g;
}

// ---------------------------------------------------------------------------------------
// Stage 4: faces of the rotation system. Half-edge h = 2 * edge + d walks the edge from its
// `from` node (d = 0) or from its `to` node (d = 1).

struct Face {
  std::vector<int> half_edges;
  std::vector<int> corners;  ///< node where half_edges[i] arrives
};

/// Traces the face left of every half-edge: arrive at a node through one end, leave
/// through the end just clockwise of it (the interior stays on the left, counter-clockwise
/// seen from the normal's side).
class FaceTracer {
 public:
  explicit FaceTracer(const Graph& g) : g_(g), slot_(2 * g.edges.size(), -1) {
    for (std::size_t v = 0; v < g.nodes.size(); ++v) refresh(static_cast<int>(v));
  }
  /// Re-reads the order of node v's ends after it changed.
  void refresh(int v) {
    const auto& inc = g_.incident[v];
    for (std::size_t i = 0; i < inc.size(); ++i) slot_[2 * inc[i].first + inc[i].second] = static_cast<int>(i);
  }
  Face trace(int h0) const {
    Face f;
    int h = h0;
    do {
      const int e = h / 2, d = h % 2;
      f.half_edges.push_back(h);
      const int arrive = d == 0 ? 1 : 0;
      const int v = arrive == 1 ? g_.edges[e].to : g_.edges[e].from;
      f.corners.push_back(v);
      const auto& inc = g_.incident[v];
      const int k = static_cast<int>(inc.size());
      const End leave = inc[(slot_[2 * e + arrive] - 1 + k) % k];
      h = 2 * leave.first + leave.second;
    } while (h != h0);
    return f;
  }

 private:
  const Graph& g_;
  std::vector<int> slot_;  ///< per edge end (2 * edge + end): its position at its node
};

/// Judges traced faces. A face is kept when it is simple (no edge walked twice, no node
/// passed twice: a patch boundary bounds a disc), turns left in total about the node
/// normals (discrete Gauss-Bonnet: the boundary of a face turns by 2 pi minus the
/// curvature it encloses; the outer face of an open sheet turns right), or by about 0 and
/// is flat, does not wind round (kMaxWinding) and is at least
/// `min_width` tolerances wide (two strokes sketched along each other bound slivers).
class FaceJudge {
 public:
  FaceJudge(const Graph& g, double min_width, const Deadline& deadline)
      : g_(g), min_width_(min_width), deadline_(deadline), sign_(g.nodes.size(), 1) {
    along_.resize(2 * g.edges.size(), 0);
    first_dir_.resize(2 * g.edges.size(), Vec3::Zero());
    last_dir_.resize(2 * g.edges.size(), Vec3::Zero());
    for (std::size_t e = 0; e < g.edges.size(); ++e)
      if (g.edges[e].alive)
        for (int d = 0; d < 2; ++d) measure(static_cast<int>(e), d);
  }
  /// Node v's normal is taken as sign * the node's normal (+1 or -1).
  int& sign(int v) { return sign_[v]; }

  /// "" when the face is kept, else why not (a LeftOutFace reason).
  std::string verdict(const Face& f) {
    if (!simple(f)) return "not simple";
    const double t = turning(f);
    if (t < -kPi / 2 || (t <= 0 && !planar(f))) return "turns right";
    if (winding(f) > kMaxWinding) return "winds around";
    if (thin(f)) return "thinner than min_width";
    return "";
  }
  /// Total length of the face's edges when kept, else 0.
  double score(const Face& f) {
    if (!verdict(f).empty()) return 0;
    double s = 0;
    for (int h : f.half_edges) s += g_.edges[h / 2].length;
    return s;
  }

 private:
  /// Turning along half-edge h about the normal of its start node, carried along it by
  /// parallel transport; the unit directions it leaves and arrives with.
  void measure(int e, int d) {
    const Edge& edge = g_.edges[e];
    Vec3 n = g_.nodes[d == 0 ? edge.from : edge.to].normal;
    const auto& p = edge.points;
    const int m = static_cast<int>(p.size());
    Vec3 prev = Vec3::Zero();
    double turning = 0;
    for (int k = 1; k < m; ++k) {
      const Vec3 dv = d == 1 ? p[m - 1 - k] - p[m - k] : p[k] - p[k - 1];
      if (dv.norm() <= 0) continue;
      const Vec3 t = dv.normalized();
      if (prev.norm() > 0) {
        turning += std::atan2(prev.cross(t).dot(n), prev.dot(t));
        n = Eigen::Quaterniond::FromTwoVectors(prev, t) * n;
      } else {
        first_dir_[2 * e + d] = t;
      }
      prev = t;
    }
    last_dir_[2 * e + d] = prev;
    along_[2 * e + d] = turning;
  }
  bool simple(const Face& f) const {
    std::set<int> edges_seen, corners_seen;
    for (int h : f.half_edges)
      if (!edges_seen.insert(h / 2).second) return false;
    for (int v : f.corners)
      if (!corners_seen.insert(v).second) return false;
    return true;
  }
  double turning(const Face& f) const {
    double turning = 0;
    const std::size_t n = f.half_edges.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int h = f.half_edges[i];
      const Edge& e = g_.edges[h / 2];
      turning += sign_[h % 2 == 0 ? e.from : e.to] * along_[h];
      const int v = f.corners[i];
      const Vec3 nv = sign_[v] * g_.nodes[v].normal;
      const Vec3 in = last_dir_[h], out = first_dir_[f.half_edges[(i + 1) % n]];
      // Interior angle: counter-clockwise from the leaving to the arriving direction.
      double interior = std::atan2(out.cross(-in).dot(nv), out.dot(-in));
      if (interior < 0) interior += 2 * kPi;
      turning += kPi - interior;
    }
    return turning;
  }
  /// Whether the face's boundary lies near a plane (its thinnest principal spread is under
  /// a tenth of its widest). A face whose boundary runs along creases only (a cylinder's
  /// cap, whose corners' normals are bisectors) turns by about 0 about the node normals;
  /// it is kept when flat, as the outer face of a bent open sheet never is.
  bool planar(const Face& f) const {
    Vec3 mean = Vec3::Zero();
    std::size_t n = 0;
    for (int h : f.half_edges)
      for (const Vec3& p : g_.edges[h / 2].points) {
        mean += p;
        ++n;
      }
    mean /= static_cast<double>(n);
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (int h : f.half_edges)
      for (const Vec3& p : g_.edges[h / 2].points) m += (p - mean) * (p - mean).transpose();
    const Eigen::Vector3d lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    return lambda[0] <= 0.01 * lambda[2];
  }
  /// Perimeter over the diagonal of the bounding box: pi for a circle, 2.8 for a square,
  /// 2 for a strip; a face that winds round a part of the network is longer.
  double winding(const Face& f) const {
    Vec3 lo = g_.nodes[f.corners[0]].position, hi = lo;
    double perimeter = 0;
    for (int h : f.half_edges) {
      const Edge& e = g_.edges[h / 2];
      perimeter += e.length;
      for (const Vec3& p : e.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    return perimeter / std::max((hi - lo).norm(), 1e-300);
  }
  bool thin(const Face& f) {
    if (min_width_ <= 0) return false;
    std::vector<int> key = f.half_edges;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    const auto it = thin_.find(key);
    if (it != thin_.end()) return it->second;
    Polyline3 loop;
    for (int h : f.half_edges) {
      const auto& p = g_.edges[h / 2].points;
      for (std::size_t k = 0; k + 1 < p.size(); ++k) loop.push_back(h % 2 ? p[p.size() - 1 - k] : p[k]);
    }
    return thin_[key] = loop_width(loop, 256, deadline_) < min_width_;
  }

  const Graph& g_;
  double min_width_;  ///< in model units
  const Deadline& deadline_;
  std::vector<int> sign_;
  std::vector<double> along_;
  std::vector<Vec3> first_dir_, last_dir_;
  std::map<std::vector<int>, bool> thin_;
};

/// Every face of the rotation system, each half-edge in exactly one.
std::vector<Face> trace_faces(const Graph& g, const FaceTracer& tracer, const Deadline& deadline) {
  std::vector<char> used(2 * g.edges.size(), 0);
  std::vector<Face> faces;
  for (std::size_t h = 0; h < used.size(); ++h) {
    if (used[h] || !g.edges[h / 2].alive) continue;
    deadline.check("cycles");
    Face f = tracer.trace(static_cast<int>(h));
    for (int x : f.half_edges) used[x] = 1;
    faces.push_back(std::move(f));
  }
  return faces;
}

// ---------------------------------------------------------------------------------------
// Stage 5: the rotation system that surfaces most. The normals estimated at junctions
// where surfaces meet at a crease (a skirt under a disc, a hull under a deck) are
// bisectors, and transport can orient them the wrong way; a wrong node turns every face
// through it into one that is not simple. Local search: per node, try the other cyclic
// orders of its ends (all of them up to degree 5, else the reversed one) with either
// normal sign, and keep a change when the kept faces through that node grow in total
// edge length. Every half-edge stays in one face, so no curve bounds more than two faces.

struct NodeState {
  std::vector<End> order;
  int sign;
};

std::vector<NodeState> candidate_states(const Graph& g, int v, int sign) {
  std::vector<End> inc = g.incident[v];
  std::vector<std::vector<End>> orders;
  if (inc.size() >= 3 && inc.size() <= 5) {
    std::sort(inc.begin() + 1, inc.end());
    do orders.push_back(inc);
    while (std::next_permutation(inc.begin() + 1, inc.end()));
  } else {
    orders.push_back(inc);
    if (inc.size() >= 3) orders.push_back({inc.rbegin(), inc.rend()});
  }
  std::vector<NodeState> out;
  for (const auto& o : orders)
    for (int s : {sign, -sign}) out.push_back({o, s});
  return out;
}

/// Total kept length of the faces through node v (each traced once).
double score_at(const Graph& g, int v, const FaceTracer& tracer, FaceJudge& judge) {
  std::set<int> seen;
  double total = 0;
  for (const End& end : g.incident[v]) {
    const int h = 2 * end.first + end.second;  // leaves v
    if (seen.count(h)) continue;
    const Face f = tracer.trace(h);
    for (int x : f.half_edges) seen.insert(x);
    total += judge.score(f);
  }
  return total;
}

void improve_rotation(Graph& g, FaceTracer& tracer, FaceJudge& judge, const Deadline& deadline) {
  double total_length = 0;
  for (const Edge& e : g.edges) total_length += e.length;
  const double eps = 1e-9 * total_length;
  for (int pass = 0; pass < 4; ++pass) {
    bool improved = false;
    for (std::size_t vi = 0; vi < g.nodes.size(); ++vi) {
      const int v = static_cast<int>(vi);
      if (g.incident[v].size() < 2) continue;
      deadline.check("cycles");
      double best = score_at(g, v, tracer, judge);
      NodeState kept{g.incident[v], judge.sign(v)};
      for (const NodeState& s : candidate_states(g, v, judge.sign(v))) {
        g.incident[v] = s.order;
        judge.sign(v) = s.sign;
        tracer.refresh(v);
        const double score = score_at(g, v, tracer, judge);
        if (score > best + eps) {
          best = score;
          kept = s;
          improved = true;
        }
      }
      g.incident[v] = kept.order;
      judge.sign(v) = kept.sign;
      tracer.refresh(v);
    }
    if (!improved) break;
  }
}

// ---------------------------------------------------------------------------------------
// Stage 6: the output network.

/// What a FaceJudge verdict (or "repeated") means, as one sentence for the response.
std::string left_out_detail(const std::string& reason) {
  if (reason == "not simple") return "the face walks a curve twice or passes a junction twice, so it bounds no disc";
  if (reason == "turns right")
    return "the loop turns clockwise about the surface normals, as an open border of the network does, "
           "along curves that bound no other face";
  if (reason == "winds around")
    return "the loop runs round part of the network (its perimeter exceeds 5 diagonals of its bounding box)";
  if (reason == "thinner than min_width")
    return "the face is narrower than the snap tolerance: a sliver between strokes drawn along each other";
  if (reason == "repeated") return "the other side of a loop that is kept as a cycle";
  return reason;
}

/// The live edges as curves named after their source curve, the kept faces as cycles.
CycleSearch assemble(const CurveNetwork& network, const Graph& g, const std::vector<Face>& faces,
                     const std::vector<std::string>& verdicts) {
  CycleSearch out;
  std::vector<int> new_index(g.edges.size(), -1);
  std::set<std::string> taken;
  for (const Curve& c : network.curves) taken.insert(c.id);
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    if (!g.edges[i].alive) continue;
    const Edge& e = g.edges[i];
    std::string id = network.curves[e.source].id;
    if (e.pieces > 1) {
      id += "." + std::to_string(e.piece);
      while (taken.count(id)) id += "'";
      taken.insert(id);
    }
    new_index[i] = static_cast<int>(out.network.curves.size());
    out.network.curves.push_back({id, e.points});
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Cycle cycle;
    for (int h : faces[f].half_edges) cycle.push_back({new_index[h / 2], h % 2 == 1});
    if (verdicts[f].empty()) {
      out.network.cycles.push_back(std::move(cycle));
    } else {
      if (verdicts[f] == "thinner than min_width") ++out.dropped_thin;
      out.left_out.push_back({std::move(cycle), verdicts[f], left_out_detail(verdicts[f])});
    }
  }
  return out;
}

void check_curves(const CurveNetwork& network) {
  if (network.curves.empty()) throw InvalidInput("/curves", "the network has no curves");
  for (std::size_t c = 0; c < network.curves.size(); ++c)
    if (network.curves[c].points.size() < 2)
      throw InvalidInput("/curves/" + std::to_string(c) + "/points", "a curve needs at least 2 points");
}

}  // namespace

CycleSearch find_cycles(const CurveNetwork& input, const FindCyclesOptions& options,
                        const Deadline& deadline) {
  check_curves(input);
  const Scale scale = network_scale(input, options);
  CurveNetwork network = input;
  network.cycles.clear();
  OvertraceOptions overtrace;
  overtrace.spacings = options.overtrace_spacings;
  overtrace.max_distance = 0.02 * scale.diagonal;
  const OvertraceResult consolidated = consolidate_overtraced_strokes(network, overtrace);
  deadline.check("cycles");
  const int gaps = close_gaps(network, curve_infos(network, scale.tolerance), scale, options.max_gap);
  const std::vector<CurveInfo> info = curve_infos(network, scale.tolerance);
  const Junctions j = find_junctions(network, info, scale, deadline);
  int snapped = 0;
  for (std::size_t i = 0; i < j.end_events; ++i)
    if ((j.nodes[j.event_node[i]].position - j.events[i].point).norm() > 1e-9 * scale.diagonal) ++snapped;
  std::vector<Edge> edges = cut_curves(network, info, j, scale);
  deadline.check("cycles");
  const int dropped = drop_dangling(edges, j.nodes.size());

  Graph g = rotation_system(j, std::move(edges), scale);
  FaceTracer tracer(g);
  FaceJudge judge(g, options.min_width * scale.tolerance, deadline);
  improve_rotation(g, tracer, judge, deadline);
  const std::vector<Face> faces = trace_faces(g, tracer, deadline);

  // A lone loop is traced on both sides: each set of edges is kept once.
  std::vector<std::string> verdicts;
  std::set<std::vector<int>> seen_edge_sets;
  for (const Face& f : faces) {
    std::string v = judge.verdict(f);
    if (v.empty()) {
      std::vector<int> key;
      for (int h : f.half_edges) key.push_back(h / 2);
      std::sort(key.begin(), key.end());
      if (!seen_edge_sets.insert(key).second) v = "repeated";
    }
    verdicts.push_back(std::move(v));
  }
  CycleSearch out = assemble(network, g, faces, verdicts);
  out.snapped_endpoints = snapped;
  out.dropped_dangling = dropped;
  out.closed_gaps = gaps;
  out.consolidated_runs = consolidated.merged_runs;
  out.overtrace_distance = consolidated.distance;
  if (out.network.cycles.empty())
    throw InvalidInput("/curves",
                       "the curves form no closed cycle (ends closer than " +
                           std::to_string(scale.tolerance) + " were joined; " + std::to_string(dropped) +
                           " dangling curve" + (dropped == 1 ? "" : "s") + " dropped, " +
                           std::to_string(out.dropped_thin) + " sliver face" +
                           (out.dropped_thin == 1 ? "" : "s") + " narrower than that left out)");
  return out;
}

}  // namespace sketchlift::quad
