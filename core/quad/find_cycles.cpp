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

namespace sketchlift::quad {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
  int index;     ///< segment i joins points i and i+1
  double s0;     ///< arclength at point i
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
  std::vector<Segment> segs;
  for (std::size_t c = 0; c < net.curves.size(); ++c)
    for (std::size_t i = 0; i + 1 < net.curves[c].points.size(); ++i)
      segs.push_back({static_cast<int>(c), static_cast<int>(i), info[c].arclength[i]});

  // Uniform grid over segment boxes (grown by the tolerance).
  const double cell = std::max(tol, scale.spacing);
  auto key = [cell](const Vec3& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / cell)),
                                    static_cast<long long>(std::floor(p.y() / cell)),
                                    static_cast<long long>(std::floor(p.z() / cell))};
  };
  std::map<std::array<long long, 3>, std::vector<int>> grid;
  std::vector<int> big;  // segments spanning too many cells: tested against everything
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const auto& pts = net.curves[segs[k].curve].points;
    const Vec3 p = pts[segs[k].index], q = pts[segs[k].index + 1];
    const auto lo = key(p.cwiseMin(q) - Vec3::Constant(tol));
    const auto hi = key(p.cwiseMax(q) + Vec3::Constant(tol));
    const long long cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    if (cells > 512) {
      big.push_back(static_cast<int>(k));
      continue;
    }
    for (long long x = lo[0]; x <= hi[0]; ++x)
      for (long long y = lo[1]; y <= hi[1]; ++y)
        for (long long z = lo[2]; z <= hi[2]; ++z) grid[{x, y, z}].push_back(static_cast<int>(k));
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
    const auto [d, tp, uq] = segment_distance(P[s.index], P[s.index + 1], Q[t.index], Q[t.index + 1]);
    if (d >= tol) continue;
    const double sa = s.s0 + tp * (P[s.index + 1] - P[s.index]).norm();
    const double sb = t.s0 + uq * (Q[t.index + 1] - Q[t.index]).norm();
    // A curve is near itself around every point; only far-apart stretches count.
    if (s.curve == t.curve && along_separation(info[s.curve], sa, sb) < 4 * tol) continue;
    const Vec3 pa = P[s.index] + tp * (P[s.index + 1] - P[s.index]);
    const Vec3 pb = Q[t.index] + uq * (Q[t.index + 1] - Q[t.index]);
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
// Union-find for clustering events into junctions.

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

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

}  // namespace

CycleSearch find_cycles(const CurveNetwork& network, const FindCyclesOptions& options,
                        const Deadline& deadline) {
  if (network.curves.empty()) throw InvalidInput("/curves", "the network has no curves");
  for (std::size_t c = 0; c < network.curves.size(); ++c)
    if (network.curves[c].points.size() < 2)
      throw InvalidInput("/curves/" + std::to_string(c) + "/points",
                         "a curve needs at least 2 points");
  const Scale scale = network_scale(network, options);
  const double tol = scale.tolerance;

  std::vector<CurveInfo> info(network.curves.size());
  for (std::size_t c = 0; c < network.curves.size(); ++c) {
    const auto& p = network.curves[c].points;
    info[c].arclength.resize(p.size(), 0);
    for (std::size_t i = 1; i < p.size(); ++i)
      info[c].arclength[i] = info[c].arclength[i - 1] + (p[i] - p[i - 1]).norm();
    info[c].length = info[c].arclength.back();
    info[c].closed = (p.front() - p.back()).norm() < tol && info[c].length > 4 * tol;
  }

  // Events: curve ends and contact points, each at an arclength on one curve.
  struct Event {
    int curve;
    double s;
    Vec3 point;        ///< where the junction should be
    bool is_end;
  };
  std::vector<Event> events;
  for (std::size_t c = 0; c < network.curves.size(); ++c) {
    const auto& p = network.curves[c].points;
    events.push_back({static_cast<int>(c), 0.0, p.front(), true});
    events.push_back({static_cast<int>(c), info[c].length, p.back(), true});
  }
  const std::size_t end_events = events.size();
  const auto contacts = find_contacts(network, info, scale, deadline);
  UnionFind uf(end_events + 2 * contacts.size());
  for (const Contact& k : contacts) {
    const int i = static_cast<int>(events.size());
    events.push_back({k.a, k.sa, k.point, false});
    events.push_back({k.b, k.sb, k.point, false});
    uf.unite(i, i + 1);
  }
  // Merge events closer than the tolerance (grid of tolerance-sized cells).
  {
    std::map<std::array<long long, 3>, std::vector<int>> grid;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const Vec3& p = events[i].point;
      grid[{static_cast<long long>(std::floor(p.x() / tol)),
            static_cast<long long>(std::floor(p.y() / tol)),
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
  deadline.check("cycles");

  // Nodes: one per cluster, at the mean of its contact points (or of its ends when it has
  // no contact: then the ends are the junction).
  std::map<int, int> node_of_root;
  std::vector<Node> nodes;
  std::vector<int> event_node(events.size());
  {
    std::map<int, std::pair<Vec3, int>> sum_contact, sum_end;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const int r = uf.find(static_cast<int>(i));
      auto& acc = events[i].is_end ? sum_end[r] : sum_contact[r];
      if (acc.second == 0) acc.first = Vec3::Zero();
      acc.first += events[i].point;
      ++acc.second;
    }
    for (std::size_t i = 0; i < events.size(); ++i) {
      const int r = uf.find(static_cast<int>(i));
      auto [it, fresh] = node_of_root.emplace(r, static_cast<int>(nodes.size()));
      if (fresh) {
        const auto c = sum_contact.find(r);
        const auto& acc = c != sum_contact.end() ? c->second : sum_end[r];
        nodes.push_back({acc.first / acc.second});
      }
      event_node[i] = it->second;
    }
  }

  // Cut every curve at its events; pieces between two events of one junction are absorbed.
  std::vector<Edge> edges;
  int snapped = 0;
  for (std::size_t i = 0; i < end_events; ++i)
    if ((nodes[event_node[i]].position - events[i].point).norm() > 1e-9 * scale.diagonal) ++snapped;
  {
    std::vector<std::vector<int>> by_curve(network.curves.size());
    for (std::size_t i = 0; i < events.size(); ++i) by_curve[events[i].curve].push_back(static_cast<int>(i));
    for (std::size_t c = 0; c < network.curves.size(); ++c) {
      auto& ev = by_curve[c];
      std::sort(ev.begin(), ev.end(), [&](int x, int y) {
        return std::tie(events[x].s, x) < std::tie(events[y].s, y);
      });
      const auto& pts = network.curves[c].points;
      const auto& arc = info[c].arclength;
      std::vector<Edge> pieces;
      int piece_no = 0;
      for (std::size_t k = 0; k + 1 < ev.size(); ++k) {
        const Event& e0 = events[ev[k]];
        const Event& e1 = events[ev[k + 1]];
        const int n0 = event_node[ev[k]], n1 = event_node[ev[k + 1]];
        const double len = e1.s - e0.s;
        if (len <= 0) continue;
        if (n0 == n1 && len < 4 * tol) continue;  // a tiny loop inside one junction
        Edge edge{n0, n1, {nodes[n0].position}, static_cast<int>(c), 0, 0};
        const double keep_off = 0.25 * scale.spacing;
        for (std::size_t i = 0; i < pts.size(); ++i) {
          if (arc[i] <= e0.s || arc[i] >= e1.s) continue;
          if ((pts[i] - nodes[n0].position).norm() < keep_off ||
              (pts[i] - nodes[n1].position).norm() < keep_off)
            continue;
          edge.points.push_back(pts[i]);
        }
        edge.points.push_back(nodes[n1].position);
        if (n0 == n1 && edge.points.size() < 4) continue;  // a loop needs some body
        edge.length = polyline_length(edge.points);
        edge.piece = ++piece_no;
        pieces.push_back(std::move(edge));
      }
      for (Edge& e : pieces) {
        e.pieces = piece_no;
        edges.push_back(std::move(e));
      }
    }
  }
  deadline.check("cycles");

  // Drop dangling chains: edges at nodes of degree 1, repeatedly.
  std::vector<int> degree(nodes.size(), 0);
  for (const Edge& e : edges) {
    ++degree[e.from];
    ++degree[e.to];
  }
  int dropped = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (Edge& e : edges) {
      if (!e.alive || (degree[e.from] != 1 && degree[e.to] != 1)) continue;
      e.alive = false;
      --degree[e.from];
      --degree[e.to];
      ++dropped;
      changed = true;
    }
  }

  // Rotation system. Edge ends incident to each node: (edge, end 0/1).
  std::vector<std::vector<std::pair<int, int>>> incident(nodes.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!edges[i].alive) continue;
    incident[edges[i].from].push_back({static_cast<int>(i), 0});
    incident[edges[i].to].push_back({static_cast<int>(i), 1});
  }
  const double reach = 3 * tol;
  auto tangent = [&](std::pair<int, int> end) {
    return end_tangent(edges[end.first], end.second, std::min(reach, edges[end.first].length / 3));
  };
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    const auto& inc = incident[v];
    if (inc.size() < 2) continue;
    if (inc.size() == 2) {
      const Vec3 n = tangent(inc[0]).cross(tangent(inc[1]));
      if (n.norm() > std::sin(10 * kPi / 180)) {
        nodes[v].normal = n.normalized();
        nodes[v].has_normal = true;
      }
      continue;
    }
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (const auto& end : inc) {
      const Vec3 t = tangent(end);
      m += t * t.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
    // Flat junction (a T, an X on a surface): the normal of the tangents' plane. A corner
    // whose tangents spread in 3D (a cube corner): the axis of their cone.
    const Eigen::Vector3d lambda = eig.eigenvalues();
    Vec3 mean = Vec3::Zero();
    for (const auto& end : inc) mean += tangent(end);
    mean /= static_cast<double>(inc.size());
    if (lambda[0] < 0.3 * lambda[1] || mean.norm() < 0.3)
      nodes[v].normal = eig.eigenvectors().col(0).normalized();
    else
      nodes[v].normal = mean.normalized();
    nodes[v].has_normal = true;
  }

  // Orient the normals consistently: grow from one node per component along the shortest
  // edges first, carrying the normal by parallel transport.
  std::vector<int> component(nodes.size(), -1);
  int components = 0;
  for (std::size_t start = 0; start < nodes.size(); ++start) {
    if (component[start] >= 0 || incident[start].empty()) continue;
    // Seed: the first node of this component with a normal.
    std::vector<int> members{static_cast<int>(start)};
    component[start] = components;
    for (std::size_t q = 0; q < members.size(); ++q)
      for (const auto& [ei, end] : incident[members[q]]) {
        const int w = end == 0 ? edges[ei].to : edges[ei].from;
        if (component[w] < 0) {
          component[w] = components;
          members.push_back(w);
        }
      }
    std::sort(members.begin(), members.end());
    int seed = -1;
    for (int v : members)
      if (nodes[v].has_normal) {
        seed = v;
        break;
      }
    if (seed < 0) {
      // A single loop of smooth joints: its vector area gives the normal.
      seed = members.front();
      Vec3 area = Vec3::Zero();
      for (int v : members)
        for (const auto& [ei, end] : incident[v]) {
          if (end != 0) continue;
          const auto& p = edges[ei].points;
          for (std::size_t i = 1; i < p.size(); ++i) area += p[i - 1].cross(p[i]);
        }
      nodes[seed].normal = area.norm() > 0 ? area.normalized() : Vec3::UnitZ();
      nodes[seed].has_normal = true;
    }
    std::vector<char> done(nodes.size(), 0);
    using Item = std::tuple<double, int, int>;  // length, edge, from-node
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    auto push_edges = [&](int v) {
      done[v] = 1;
      for (const auto& [ei, end] : incident[v]) queue.emplace(edges[ei].length, ei, v);
    };
    push_edges(seed);
    while (!queue.empty()) {
      const auto [len, ei, from] = queue.top();
      queue.pop();
      const Edge& e = edges[ei];
      const int end = e.from == from ? 0 : 1;
      const int to = end == 0 ? e.to : e.from;
      if (done[to]) continue;
      const Vec3 carried = transport(e, end, nodes[from].normal);
      if (nodes[to].has_normal) {
        if (carried.dot(nodes[to].normal) < 0) nodes[to].normal = -nodes[to].normal;
      } else {
        nodes[to].normal = carried.normalized();
        nodes[to].has_normal = true;
      }
      push_edges(to);
    }
    // Global sign: outward (away from the component's centre); a flat component faces the
    // axis its mean normal leans on most.
    Vec3 centre = Vec3::Zero();
    for (int v : members) centre += nodes[v].position;
    centre /= static_cast<double>(members.size());
    double outward = 0;
    Vec3 mean = Vec3::Zero();
    for (int v : members) {
      outward += nodes[v].normal.dot(nodes[v].position - centre);
      mean += nodes[v].normal;
    }
    bool flip = false;
    if (std::abs(outward) > 1e-6 * scale.diagonal * static_cast<double>(members.size())) {
      flip = outward < 0;
    } else {
      int axis = 0;
      mean.cwiseAbs().maxCoeff(&axis);
      flip = mean[axis] < 0;
    }
    if (flip)
      for (int v : members) nodes[v].normal = -nodes[v].normal;
    ++components;
  }

  // Order edge ends counter-clockwise about each node's normal.
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    auto& inc = incident[v];
    if (inc.size() < 2) continue;
    const Vec3 n = nodes[v].normal;
    Vec3 e1 = n.unitOrthogonal();
    const Vec3 t0 = tangent(inc[0]) - n * n.dot(tangent(inc[0]));
    if (t0.norm() > 1e-9) e1 = t0.normalized();
    const Vec3 e2 = n.cross(e1);
    std::vector<std::pair<double, std::pair<int, int>>> keyed;
    for (const auto& end : inc) {
      const Vec3 t = tangent(end);
      double a = std::atan2(t.dot(e2), t.dot(e1));
      if (a < 0) a += 2 * kPi;
      keyed.push_back({a, end});
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < inc.size(); ++i) inc[i] = keyed[i].second;
  }
  std::map<std::pair<int, int>, std::pair<int, int>> slot;  // end -> (node, position)
  for (std::size_t v = 0; v < nodes.size(); ++v)
    for (std::size_t i = 0; i < incident[v].size(); ++i)
      slot[incident[v][i]] = {static_cast<int>(v), static_cast<int>(i)};

  // Trace faces: arrive at a node through one end, leave through the end just clockwise of
  // it, so that each face keeps its interior on the left (counter-clockwise from outside).
  struct Face {
    std::vector<std::pair<int, bool>> steps;  // edge, reversed
    std::vector<int> corners;
  };
  std::vector<Face> faces;
  std::set<std::pair<int, int>> used;  // (edge, direction) half-edges
  for (std::size_t ei = 0; ei < edges.size(); ++ei) {
    if (!edges[ei].alive) continue;
    for (int dir = 0; dir < 2; ++dir) {
      if (used.count({static_cast<int>(ei), dir})) continue;
      Face face;
      int e = static_cast<int>(ei), d = dir;
      bool ok = true;
      while (!used.count({e, d})) {
        deadline.check("cycles");
        used.insert({e, d});
        face.steps.push_back({e, d == 1});
        const std::pair<int, int> arrive{e, d == 0 ? 1 : 0};
        const auto [v, pos] = slot.at(arrive);
        face.corners.push_back(v);
        const auto& inc = incident[v];
        const int k = static_cast<int>(inc.size());
        const auto leave = inc[(pos - 1 + k) % k];
        e = leave.first;
        d = leave.second == 0 ? 0 : 1;
        if (face.steps.size() > 4 * edges.size()) {
          ok = false;
          break;
        }
      }
      if (ok && e == face.steps.front().first && d == (face.steps.front().second ? 1 : 0))
        faces.push_back(std::move(face));
    }
  }

  // Keep the simple faces that turn left in total (discrete Gauss-Bonnet: the turning of a face's
  // boundary about the surface normal is 2*pi minus the curvature it encloses, so positive for
  // any face that is not a sphere's worth of curvature; the outer face of an open sheet turns
  // right), each set of edges once (a lone loop is traced on both sides).
  auto segment_dir = [&](int e, bool rev, bool at_start) {
    const auto& p = edges[e].points;
    const std::size_t m = p.size();
    Vec3 d;
    if (!rev) d = at_start ? p[1] - p[0] : p[m - 1] - p[m - 2];
    else d = at_start ? p[m - 2] - p[m - 1] : p[0] - p[1];
    return d.normalized();
  };
  std::vector<Cycle> cycles;
  std::set<std::vector<int>> seen_edge_sets;
  int thin = 0;
  for (const Face& f : faces) {
    double turning = 0;
    for (std::size_t i = 0; i < f.steps.size(); ++i) {
      const auto [e, rev] = f.steps[i];
      const Edge& edge = edges[e];
      const int start_end = rev ? 1 : 0;
      // Along the edge: signed turning about the transported normal.
      Vec3 n = nodes[start_end == 0 ? edge.from : edge.to].normal;
      const auto& p = edge.points;
      const int m = static_cast<int>(p.size());
      Vec3 prev = Vec3::Zero();
      for (int k = 1; k < m; ++k) {
        const Vec3 d = rev ? p[m - 1 - k] - p[m - k] : p[k] - p[k - 1];
        if (d.norm() <= 0) continue;
        const Vec3 t = d.normalized();
        if (prev.norm() > 0) {
          turning += std::atan2(prev.cross(t).dot(n), prev.dot(t));
          n = Eigen::Quaterniond::FromTwoVectors(prev, t) * n;
        }
        prev = t;
      }
      // At the corner where this step arrives.
      const int v = f.corners[i];
      const auto [e2, rev2] = f.steps[(i + 1) % f.steps.size()];
      const Vec3 nv = nodes[v].normal;
      const Vec3 in = segment_dir(e, rev, false);
      const Vec3 out = segment_dir(e2, rev2, true);
      // Interior angle: counter-clockwise from the leaving to the arriving direction.
      double interior = std::atan2(out.cross(-in).dot(nv), out.dot(-in));
      if (interior < 0) interior += 2 * kPi;
      turning += kPi - interior;
    }
    if (turning <= 0) continue;
    // A patch boundary is a simple loop: a face that walks a curve twice (a bridge between
    // two parts) or passes a junction twice (a figure eight) bounds no disk.
    std::set<int> edges_seen, corners_seen;
    bool simple = true;
    for (const auto& step : f.steps) simple &= edges_seen.insert(step.first).second;
    for (int v : f.corners) simple &= corners_seen.insert(v).second;
    if (!simple) continue;
    std::vector<int> key;
    for (const auto& step : f.steps) key.push_back(step.first);
    std::sort(key.begin(), key.end());
    if (!seen_edge_sets.insert(key).second) continue;
    // A face narrower than the snapping distance is two strokes drawn along each other (an
    // over-traced edge), joined at a few contacts: a sliver, not a surface to mesh.
    if (options.min_width > 0) {
      Polyline3 loop;
      for (const auto& [e, rev] : f.steps) {
        const auto& p = edges[e].points;
        for (std::size_t k = 0; k + 1 < p.size(); ++k) loop.push_back(rev ? p[p.size() - 1 - k] : p[k]);
      }
      if (loop_width(loop, 256, deadline) < options.min_width * tol) {
        ++thin;
        continue;
      }
    }
    Cycle cycle;
    for (const auto& [e, rev] : f.steps) cycle.push_back({e, rev});
    cycles.push_back(std::move(cycle));
  }
  if (cycles.empty())
    throw InvalidInput("/curves",
                       "the curves form no closed cycle (ends closer than " +
                           std::to_string(tol) + " were joined; " + std::to_string(dropped) +
                           " dangling curve" + (dropped == 1 ? "" : "s") + " dropped, " +
                           std::to_string(thin) + " sliver face" + (thin == 1 ? "" : "s") +
                           " narrower than that left out)");

  // The output network: live edges, named after their source curve.
  CycleSearch out;
  out.snapped_endpoints = snapped;
  out.dropped_dangling = dropped;
  out.dropped_thin = thin;
  std::vector<int> new_index(edges.size(), -1);
  std::set<std::string> taken;
  for (const Curve& c : network.curves) taken.insert(c.id);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!edges[i].alive) continue;
    const Edge& e = edges[i];
    std::string id = network.curves[e.source].id;
    if (e.pieces > 1) {
      id += "." + std::to_string(e.piece);
      while (taken.count(id)) id += "'";
      taken.insert(id);
    }
    new_index[i] = static_cast<int>(out.network.curves.size());
    out.network.curves.push_back({id, e.points});
  }
  for (Cycle& c : cycles) {
    for (CurveRef& r : c) r.curve = new_index[r.curve];
    out.network.cycles.push_back(std::move(c));
  }
  return out;
}

}  // namespace sketchlift::quad
