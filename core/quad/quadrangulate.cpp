#include "core/quad/quadrangulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/geometry/exact_rescale.h"
#include "core/geometry/polyline_search.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/mesh/untangle.h"
#include "core/quad/coons_patch.h"
#include "core/quad/corners.h"
#include "core/quad/cycle_boundary.h"
#include "core/quad/cycle_layout.h"
#include "core/quad/find_cycles.h"
#include "core/quad/interior_loops.h"
#include "core/quad/interval_assignment.h"
#include "core/quad/parallel_cycles.h"
#include "core/quad/transition_patch.h"
#include "core/union_find.h"

namespace sketchlift::quad {
namespace {

/// Whether `x` lies within `tol` of a segment of `line`.
bool near_polyline(const Vec3& x, const Polyline3& line, double tol) {
  for (size_t i = 0; i + 1 < line.size(); ++i)
    if (geometry::segment_distance_squared(x, line[i], line[i + 1]) <= tol * tol) return true;
  return false;
}

// The pipeline (docs/design/quad_four_sided.md):
//   cycles       validate curves, walk each cycle into a CycleBoundary
//   segmentation corners per cycle; a layouter turns each cycle into four-sided patches
//                whose sides are chains of spans (pieces of curves between breakpoints)
//   layout       one interval count per span, equal on opposite sides of every patch
//   meshing      sample every span once (so shared curves weld), one Coons grid per patch
// A layouter for general cycles plugs in at `layout_cycle`: it may add interior spans
// (polylines between new nodes) to the SpanGraph and return several patches per cycle.

using Clock = std::chrono::steady_clock;

/// A polyline between two nodes; the unit that gets one interval count and one sampling.
struct Span {
  Polyline3 points;         ///< from node[0] to node[1]
  std::array<int, 2> node;  ///< node ids (mesh vertex ids of its ends)
  double length = 0;
  int curve = -1;           ///< input curve it lies on (-1: an interior curve of a layout)
  int first_point = -1;     ///< index of points[0] in that curve
};

struct SpanUse {
  int span = -1;
  bool reversed = false;
};

/// One four-sided patch of a cycle's layout: side k runs from corner k to corner k+1.
struct PatchLayout {
  int cycle = -1;
  std::array<std::vector<SpanUse>, 4> sides;
};

/// Nodes (shared vertices) and spans of the whole network.
struct SpanGraph {
  std::vector<Vec3> nodes;
  std::vector<Span> spans;
};

double polyline_length(const Polyline3& p) {
  double s = 0;
  for (size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
  return s;
}

/// `n` intervals of equal arc length along `p`: n + 1 points from p.front() to p.back().
Polyline3 resample(const Polyline3& p, int n) {
  Polyline3 out;
  out.reserve(static_cast<size_t>(n) + 1);
  out.push_back(p.front());
  const double len = polyline_length(p);
  size_t seg = 0;
  double seg_start = 0;
  for (int k = 1; k < n; ++k) {
    const double s = len * k / n;
    while (seg + 2 < p.size() && seg_start + (p[seg + 1] - p[seg]).norm() < s) {
      seg_start += (p[seg + 1] - p[seg]).norm();
      ++seg;
    }
    const double l = (p[seg + 1] - p[seg]).norm();
    const double t = l > 0 ? std::clamp((s - seg_start) / l, 0.0, 1.0) : 0.0;
    out.push_back((1 - t) * p[seg] + t * p[seg + 1]);
  }
  out.push_back(p.back());
  return out;
}


std::string cycle_where(int c) { return "/cycles/" + std::to_string(c); }

/// Median distance between consecutive samples of a cycle's boundary.
double median_spacing(const CycleBoundary& b) {
  std::vector<double> d;
  d.reserve(b.points.size());
  for (size_t k = 0; k < b.points.size(); ++k) d.push_back((b.points[(k + 1) % b.points.size()] - b.points[k]).norm());
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

/// Boundary sample index of every vertex of a general layout that lies on the cycle
/// (-1 for interior ones); the layout's breaks were snapped onto samples.
std::vector<int> layout_vertex_samples(const CycleLayout& l, const CycleBoundary& b) {
  std::vector<int> out(l.vertices.size(), -1);
  std::vector<char> on_boundary(l.vertices.size(), 0);
  for (size_t e = 0; e < l.curves.size(); ++e)
    if (l.curve_segment[e] >= 0) on_boundary[l.curve_ends[e][0]] = on_boundary[l.curve_ends[e][1]] = 1;
  for (size_t v = 0; v < l.vertices.size(); ++v) {
    if (!on_boundary[v]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < b.points.size(); ++k) {
      const double d = (b.points[k] - l.vertices[v]).squaredNorm();
      if (d < best) { best = d; out[v] = static_cast<int>(k); }
    }
  }
  return out;
}

std::vector<int> layout_boundary_samples(const CycleLayout& l, const CycleBoundary& b) {
  std::vector<int> out;
  for (int k : layout_vertex_samples(l, b))
    if (k >= 0) out.push_back(k);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Boundary sample of cycle boundary `b` on `curve` at its point `point`, found by walking
/// from sample `from` (which is on that curve) towards it; -1 when the walk leaves the curve.
int sample_on_curve(const CycleBoundary& b, int from, int curve, int point) {
  const int m = static_cast<int>(b.points.size());
  for (int dir : {1, -1}) {
    for (int k = from, steps = 0; steps <= m; k = (k + dir + m) % m, ++steps) {
      if (b.curve[static_cast<size_t>(k)] != curve) break;
      if (b.curve_point[static_cast<size_t>(k)] == point) return k;
    }
  }
  return -1;
}

/// Thesis 3.3, first stage: a segment break of one cycle that lies within `threshold` (arc
/// length along the curve) of a break another cycle has on the same curve is moved onto that
/// break, so the two cycles meet there instead of leaving a short span that ends in a
/// T-junction. Curve ends and each cycle's real corners (`fixed`, boundary samples) never
/// move, no break moves past another break of its own cycle or by more than a quarter of
/// either of its segments (small faces keep their layout), and a break something moved onto
/// stays. Returns per cycle the moved samples (old -> new); closest pairs first.
std::vector<std::map<int, int>> merge_close_breaks(const CurveNetwork& net, const std::vector<CycleBoundary>& boundary,
                                                   const std::vector<std::vector<int>>& breaks,
                                                   const std::vector<std::vector<int>>& fixed, double threshold) {
  struct Entry {
    int point, cycle, sample;
    bool fixed;
    double room;  ///< a quarter of the shorter of its cycle's two segments at the break
  };
  const size_t n_cycles = boundary.size();
  std::vector<std::vector<Entry>> on_curve(net.curves.size());
  for (size_t c = 0; c < n_cycles; ++c) {
    const CycleBoundary& b = boundary[c];
    std::vector<int> own = breaks[c];
    std::sort(own.begin(), own.end());
    const size_t n = own.size();
    for (size_t i = 0; i < n; ++i) {
      const int k = own[i];
      const int cv = b.curve[static_cast<size_t>(k)], p = b.curve_point[static_cast<size_t>(k)];
      const int last = static_cast<int>(net.curves[static_cast<size_t>(cv)].points.size()) - 1;
      const bool pinned = p == 0 || p == last || std::binary_search(fixed[c].begin(), fixed[c].end(), k);
      auto along = [&](int from, int to) {  // boundary arc length from sample `from` forward to `to`
        const double d = b.arc[static_cast<size_t>(to)] - b.arc[static_cast<size_t>(from)];
        return d > 0 ? d : d + b.length;
      };
      const double room = n < 2 ? 0 : 0.25 * std::min(along(own[(i + n - 1) % n], k), along(k, own[(i + 1) % n]));
      on_curve[static_cast<size_t>(cv)].push_back({p, static_cast<int>(c), k, pinned, room});
    }
  }
  std::vector<std::map<int, int>> moved(n_cycles);
  for (size_t cv = 0; cv < on_curve.size(); ++cv) {
    std::vector<Entry>& es = on_curve[cv];
    if (es.size() < 2) continue;
    std::sort(es.begin(), es.end(), [](const Entry& a, const Entry& b) {
      return a.point != b.point ? a.point < b.point : a.cycle < b.cycle;
    });
    const Polyline3& pts = net.curves[cv].points;
    std::vector<double> arc(pts.size(), 0);
    for (size_t k = 1; k < pts.size(); ++k) arc[k] = arc[k - 1] + (pts[k] - pts[k - 1]).norm();
    // Candidate moves x -> y: y the nearest break of another cycle on either side.
    struct Move {
      double gap;
      size_t x, y;
    };
    std::vector<Move> moves;
    for (size_t x = 0; x < es.size(); ++x) {
      if (es[x].fixed) continue;
      for (int dir : {-1, 1}) {
        for (long y = static_cast<long>(x) + dir; y >= 0 && y < static_cast<long>(es.size()); y += dir) {
          const Entry& e = es[static_cast<size_t>(y)];
          if (e.cycle == es[x].cycle) break;  // never past a break of its own cycle
          if (e.point == es[x].point) continue;
          const double gap = std::fabs(arc[static_cast<size_t>(e.point)] - arc[static_cast<size_t>(es[x].point)]);
          if (gap <= threshold && gap <= es[x].room) moves.push_back({gap, x, static_cast<size_t>(y)});
          break;
        }
      }
    }
    std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) { return a.gap < b.gap; });
    std::vector<char> done(es.size(), 0), anchored(es.size(), 0);
    for (const Move& mv : moves) {
      if (done[mv.x] || anchored[mv.x] || done[mv.y]) continue;
      const Entry& x = es[mv.x];
      const int k = sample_on_curve(boundary[static_cast<size_t>(x.cycle)], x.sample, static_cast<int>(cv), es[mv.y].point);
      if (k < 0) continue;
      moved[static_cast<size_t>(x.cycle)][x.sample] = k;
      done[mv.x] = 1;
      anchored[mv.y] = 1;
    }
  }
  return moved;
}

struct StageTimer {
  const QuadrangulateOptions& options;
  Clock::time_point start = Clock::now();
  void done(std::string_view stage) {
    const auto now = Clock::now();
    if (options.on_stage) options.on_stage(stage, std::chrono::duration<double>(now - start).count());
    start = now;
  }
};

/// Inserts evenly spaced points into every curve edge longer than diagonal / 400 (or longer,
/// so that the network gains at most ~200,000 points), leaving the geometry unchanged. A
/// polygon given by its corners alone has too few samples for the layouter's segment breaks,
/// which lie on samples (docs/design/networks.md).
void densify_curves(CurveNetwork& network, double diagonal) {
  double total = 0;
  for (const Curve& c : network.curves) total += polyline_length(c.points);
  const double spacing = std::max(diagonal / 400.0, total / 200000.0);
  for (Curve& c : network.curves) {
    Polyline3 out;
    out.reserve(c.points.size());
    for (size_t k = 0; k + 1 < c.points.size(); ++k) {
      const Vec3 a = c.points[k], b = c.points[k + 1];
      const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
      for (int i = 0; i < pieces; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / pieces));
    }
    out.push_back(c.points.back());
    c.points = std::move(out);
  }
}

/// Removes the faces of the patches of every cycle c with drop[c] (and those patches), then
/// every vertex no face uses, keeping order; renumbers patch corners and first faces and the
/// cycles' segment vertices (those of a dropped cycle are cleared).
void drop_cycles(Quadrangulation& result, std::vector<std::vector<int>>& segment_vertices,
                 const std::vector<char>& drop) {
  PolyMesh& mesh = result.mesh;
  PolyMesh kept;
  std::vector<Patch> kept_patches;
  for (Patch p : result.patches) {
    if (drop[static_cast<size_t>(p.cycle)]) continue;
    const int first = static_cast<int>(kept.faces.size());
    for (int f = p.first_face; f < p.first_face + p.face_count; ++f)
      kept.faces.push_back(std::move(mesh.faces[static_cast<size_t>(f)]));
    p.first_face = first;
    kept_patches.push_back(p);
  }
  std::vector<int> remap(mesh.vertices.size(), -1);
  for (const auto& f : kept.faces) {
    for (int v : f) remap[static_cast<size_t>(v)] = 0;
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (remap[v] == 0) {
      remap[v] = static_cast<int>(kept.vertices.size());
      kept.vertices.push_back(mesh.vertices[v]);
    }
  }
  for (auto& f : kept.faces) {
    for (int& v : f) v = remap[static_cast<size_t>(v)];
  }
  for (Patch& p : kept_patches) {
    for (int& v : p.corners) v = remap[static_cast<size_t>(v)];
  }
  for (size_t c = 0; c < segment_vertices.size(); ++c) {
    if (drop[c]) segment_vertices[c].clear();
    for (int& v : segment_vertices[c]) v = v < 0 ? -1 : remap[static_cast<size_t>(v)];
  }
  mesh = std::move(kept);
  result.patches = std::move(kept_patches);
}

/// The network scaled by 2^k (exact): its curves and the lengths among the options.
CurveNetwork scaled_network(const CurveNetwork& input, int k) {
  CurveNetwork out = input;
  for (Curve& c : out.curves)
    for (Vec3& p : c.points) p = geometry::scaled(p, k);
  return out;
}

/// Maps every length of `result` back by 2^k (exact).
void scale_result(Quadrangulation& result, int k) {
  for (Vec3& v : result.mesh.vertices) v = geometry::scaled(v, k);
  for (CycleReport& c : result.cycles)
    for (Vec3& p : c.boundary) p = geometry::scaled(p, k);
  for (Curve& c : result.network.curves)
    for (Vec3& p : c.points) p = geometry::scaled(p, k);
}

Quadrangulation quadrangulate_at_scale(const CurveNetwork& input, const QuadrangulateOptions& options,
                                       const Deadline& deadline);

}  // namespace

Quadrangulation quadrangulate(const CurveNetwork& input, const QuadrangulateOptions& options,
                              const Deadline& deadline) {
  std::vector<Polyline3> lines;
  lines.reserve(input.curves.size());
  for (const Curve& c : input.curves) lines.push_back(c.points);
  const int k = geometry::rescale_exponent(geometry::max_abs_coordinate(lines));
  if (k == 0) return quadrangulate_at_scale(input, options, deadline);
  QuadrangulateOptions unit = options;
  if (unit.edge_length > 0) unit.edge_length = std::ldexp(unit.edge_length, -k);
  Quadrangulation result = quadrangulate_at_scale(scaled_network(input, -k), unit, deadline);
  scale_result(result, k);
  return result;
}

namespace {

/// The state of one quadrangulation, filled in stage by stage (quadrangulate_at_scale).
struct Pipeline {
  const CurveNetwork& input;
  const QuadrangulateOptions& options;
  const Deadline& deadline;
  StageTimer timer;
  Quadrangulation result;
  double input_diagonal = 0, diagonal = 0;
  double h = 0;          ///< target edge length
  double join_tol = 0;   ///< model units
  int n_cycles = 0;
  std::vector<CycleBoundary> boundary;
  BridgedNetwork holes;
  std::vector<std::vector<int>> corner_samples, real_corners;  ///< real corners are never merged (3.3)
  std::vector<std::optional<CycleLayout>> general;
  /// Per cycle: why it is not surfaced ({reason, problem}; CycleReport::reason).
  std::vector<std::optional<std::pair<std::string, std::string>>> unsurfaced;
  std::vector<LeftOutFace> left_out;  ///< faces find_cycles traced and did not keep
  std::vector<std::vector<int>> segment_samples, segment_vertices;
  std::vector<std::map<int, int>> merged_breaks;
  size_t n_curves = 0;
  std::vector<std::vector<int>> breaks;  ///< per curve, sorted sample indices
  SpanGraph graph;
  std::vector<std::pair<int, int>> keys;  ///< breakpoints (curve, point)
  std::map<std::pair<int, int>, int> key_index;
  std::vector<int> key_node;
  std::map<std::pair<int, int>, int> span_at;  ///< (curve, first point) -> span
  std::vector<PatchLayout> patches;
  std::vector<SumConstraint> constraints;
  IntervalAssignment counts;
  std::vector<std::vector<int>> span_ids;     ///< per span: mesh vertex ids from node[0] to node[1]
  std::vector<std::vector<double>> span_t;    ///< per span: their arc-length fractions
  std::vector<char> on_curve;                 ///< per mesh vertex: lies on an input curve
  std::vector<char> violated;                 ///< per constraint: sides left unequal
  std::vector<int> transition_irregular;      ///< per cycle: irregular vertices of its transition patches
  /// Unequal sides meshed over a resampled side, as mesh_patch() found them; `patch` indexes
  /// `patches` and `vertices` is empty until report().
  std::vector<TJunctionSide> unequal_sides;
  std::vector<Polyline3> unequal_side_points;  ///< per unequal side: the side at input resolution

  Pipeline(const CurveNetwork& in, const QuadrangulateOptions& opt, const Deadline& d)
      : input(in), options(opt), deadline(d), timer{opt} {}

  void prepare_cycles();
  void segment_cycles();
  bool segment_general(int c);
  std::vector<int> segment_starts(int c) const;
  void locate_segment_starts();
  void merge_breaks();
  void collect_breakpoints();
  void build_nodes();
  void build_spans();
  std::vector<SpanUse> walk(int c, int from, int to) const;
  void general_patches(int c);
  void layout_patches();
  void assign_counts(bool even);
  void sample_spans();
  struct PatchSides {
    std::array<std::vector<int>, 4> ids;     ///< mesh vertex ids, corner k to corner k + 1
    std::array<std::vector<double>, 4> par;  ///< their arc-length fractions along the side
    std::array<Polyline3, 4> full;           ///< the side at input resolution
  };
  PatchSides patch_sides(size_t pi) const;
  CoonsBoundary coons_boundary(const PatchSides& sides) const;
  void resample_unequal_sides(size_t pi, PatchSides& sides);
  void record_unequal_sides(size_t pi, const PatchSides& sides, const std::string& reason);
  void report_t_junctions(const MeshCheck& check);
  void report_unshared_t_junctions(const std::vector<char>& attributed);
  std::vector<int> last_check_t_vertices;  ///< check_mesh's T-junction vertices (report())
  void add_transition_patch(size_t pi, const PatchSides& sides, const TransitionMesh& t);
  void add_grid_patch(size_t pi, const PatchSides& sides);
  void mesh_patch(size_t pi);
  void tidy_mesh();
  bool drop_folded_cycles();
  void lay_out_and_mesh(bool even = false);
  bool any_odd_mismatch() const;
  std::vector<int> face_cycles() const;
  std::vector<char> folded_cycles() const;
  void make_mismatches_even();
  void report_left_out_faces();
  void report();

  bool is_break(int curve, int point) const {
    const auto& br = breaks[static_cast<size_t>(curve)];
    return std::binary_search(br.begin(), br.end(), point);
  }
};

/// Stage "cycles": the network with its cycles (found when none are given), densified; the
/// walked boundary of every cycle; faces with holes bridged (core/quad/interior_loops.h).
void Pipeline::prepare_cycles() {
  const CurveNetwork& net = result.network;
  input_diagonal = validate_curves(input);
  if (input.cycles.empty() && !input.holes.empty()) {
    throw InvalidInput("/holes", "holes name cycles by index: they need explicit cycles");
  }
  if (input.cycles.empty()) {
    CycleSearch search = find_cycles(input, FindCyclesOptions{}, deadline);
    result.network = std::move(search.network);
    left_out = std::move(search.left_out);
  } else {
    result.network = input;
    for (size_t c = 0; c < input.cycles.size(); ++c)
      if (walks_back_along_itself(
              cycle_boundary(input, static_cast<int>(c), CycleBoundaryOptions{options.join_tolerance * input_diagonal})
                  .points))
        throw InvalidInput("/cycles/" + std::to_string(c),
                           "the cycle encloses no area: it walks back along its own points");
  }
  diagonal = input.cycles.empty() ? validate_curves(result.network) : input_diagonal;
  densify_curves(result.network, diagonal);
  h = (options.edge_length > 0 && std::isfinite(options.edge_length))
                       ? options.edge_length
                       : diagonal / 50.0;
  join_tol = options.join_tolerance * diagonal;
  n_cycles = static_cast<int>(net.cycles.size());
  if (n_cycles == 0) throw InvalidInput("/cycles", "the network has no cycles to surface");
  boundary.reserve(static_cast<size_t>(n_cycles));
  for (int c = 0; c < n_cycles; ++c) {
    deadline.check("cycles");
    boundary.push_back(cycle_boundary(net, c, CycleBoundaryOptions{join_tol}));
  }
  // Faces with holes become bridged cycles; hole cycles are boundaries only (interior_loops.h).
  holes = bridge_network_holes(net, boundary);
  if (!net.holes.empty()) {
    result.network = holes.network;
    for (int c = 0; c < n_cycles; ++c) boundary[static_cast<size_t>(c)] = cycle_boundary(net, c, CycleBoundaryOptions{join_tol});
  }
  timer.done("cycles");
}

/// Stage "segmentation", per cycle: its corners (thesis 3.2.1); a cycle without exactly four
/// takes the general layout of 3.2, whose boundary vertices become its breaks. A found cycle
/// the layouter cannot surface is recorded in `unsurfaced`.
void Pipeline::segment_cycles() {
  corner_samples.assign(static_cast<size_t>(n_cycles), {});
  real_corners.assign(static_cast<size_t>(n_cycles), {});  // never merged (3.3)
  general.assign(static_cast<size_t>(n_cycles), std::nullopt);
  unsurfaced.assign(static_cast<size_t>(n_cycles), std::nullopt);
  // Cycles are laid out independently, each writing only its own entries.
  parallel_cycles(n_cycles, options.layout_threads, [&](int c) {
    deadline.check("segmentation");
    if (holes.is_hole[static_cast<size_t>(c)]) return;
    const CycleBoundary& b = boundary[static_cast<size_t>(c)];
    const Corners corners = find_corners(b.points, b.step_start, options.corners);
    corner_samples[static_cast<size_t>(c)] = corners.samples;
    real_corners[static_cast<size_t>(c)] = corners.samples;
    if (corners.samples.size() != 4 || holes.has_holes[static_cast<size_t>(c)]) {
      // Not four-cornered: the general layouter (thesis 3.2, core/quad/cycle_layout.h);
      // its boundary vertices become this cycle's breakpoints.
      segment_general(c);
    }
  });
}

/// Cycle c laid out by the general layouter; its boundary vertices become its breaks. A found cycle it cannot lay out is recorded in
/// `unsurfaced`; a requested one throws. Returns whether it was laid out.
bool Pipeline::segment_general(int c) {
  const CycleBoundary& b = boundary[static_cast<size_t>(c)];
  CycleLayoutOptions lo;
  lo.segmentation.corners = options.corners;
  lo.snap_to_samples = true;
  lo.error_pointer = cycle_where(c);
  lo.fold_check_edge_length = h;
  // No segment shorter than two sample spacings: the breaks are snapped to samples, and
  // a small face of a dense sketch holds only 10-20 of them (docs/design/networks.md).
  const double min_fraction = 2 * median_spacing(b) / b.length;
  lo.refinement.min_segment_fraction = std::max(lo.refinement.min_segment_fraction, min_fraction);
  lo.segmentation.min_segment_fraction = std::max(lo.segmentation.min_segment_fraction, min_fraction);
  if (holes.has_holes[static_cast<size_t>(c)]) add_hole_layout_options(holes, c, b, lo);
  try {
    general[static_cast<size_t>(c)] = cycle_layout(b.points, b.step_start, lo, deadline);
  } catch (const Unsolvable& e) {
    // A cycle the request named must be surfaced; a found one is skipped and reported
    // (CycleReport::surfaced), so one odd face does not fail the whole network.
    if (!input.cycles.empty()) throw;
    unsurfaced[static_cast<size_t>(c)] = std::make_pair(std::string("no quad layout"), std::string(e.what()));
    corner_samples[static_cast<size_t>(c)].clear();
    return false;
  }
  corner_samples[static_cast<size_t>(c)] = layout_boundary_samples(*general[static_cast<size_t>(c)], b);
  return true;
}

/// Boundary sample at the start of every segment of cycle c (reported, for diagnostics).
std::vector<int> Pipeline::segment_starts(int c) const {
  const auto& l = general[static_cast<size_t>(c)];
  if (!l) return corner_samples[static_cast<size_t>(c)];
  std::vector<int> out;
  const Polyline3& pts = boundary[static_cast<size_t>(c)].points;
  for (int k = 0; k < l->segments(); ++k) {
    const Vec3 at = l->boundary.at(l->segmentation.start(k));
    int best = 0;
    for (size_t q = 1; q < pts.size(); ++q)
      if ((pts[q] - at).squaredNorm() < (pts[static_cast<size_t>(best)] - at).squaredNorm()) best = static_cast<int>(q);
    out.push_back(best);
  }
  return out;
}

void Pipeline::locate_segment_starts() {
  segment_samples.assign(static_cast<size_t>(n_cycles), {});
  segment_vertices.assign(static_cast<size_t>(n_cycles), {});
  for (int c = 0; c < n_cycles; ++c) segment_samples[static_cast<size_t>(c)] = segment_starts(c);
}

void Pipeline::merge_breaks() {
  const CurveNetwork& net = result.network;
  // Thesis 3.3: breaks of neighbouring cycles that nearly meet on a shared curve are merged.
  merged_breaks.assign(static_cast<size_t>(n_cycles), {});
  if (options.break_merge_spacings > 0) {
    std::vector<double> spacing;
    for (const Curve& cv : net.curves)
      for (size_t k = 1; k < cv.points.size(); ++k) spacing.push_back((cv.points[k] - cv.points[k - 1]).norm());
    std::nth_element(spacing.begin(), spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2), spacing.end());
    const double delta = spacing.empty() ? 0 : spacing[spacing.size() / 2];
    std::vector<std::vector<int>> fixed = real_corners;
    for (int c = 0; c < n_cycles; ++c)
      if (holes.has_holes[static_cast<size_t>(c)]) fixed[static_cast<size_t>(c)] = corner_samples[static_cast<size_t>(c)];
    for (auto& f : fixed) std::sort(f.begin(), f.end());
    merged_breaks = merge_close_breaks(net, boundary, corner_samples, fixed, options.break_merge_spacings * delta);
    for (int c = 0; c < n_cycles; ++c) {
      const auto& moved = merged_breaks[static_cast<size_t>(c)];
      for (auto* list : {&corner_samples[static_cast<size_t>(c)], &segment_samples[static_cast<size_t>(c)]})
        for (int& k : *list)
          if (const auto it = moved.find(k); it != moved.end()) k = it->second;
    }
  }
}

void Pipeline::collect_breakpoints() {
  const CurveNetwork& net = result.network;
  // Breakpoints: both ends of every used curve plus every corner of every cycle using it.
  n_curves = net.curves.size();
  breaks.assign(n_curves, {});
  for (int c = 0; c < n_cycles; ++c) {
    const CycleBoundary& b = boundary[static_cast<size_t>(c)];
    for (const CurveRef& r : net.cycles[static_cast<size_t>(c)]) {
      auto& br = breaks[static_cast<size_t>(r.curve)];
      br.push_back(0);
      br.push_back(static_cast<int>(net.curves[static_cast<size_t>(r.curve)].points.size()) - 1);
    }
    for (int k : corner_samples[static_cast<size_t>(c)]) {
      breaks[static_cast<size_t>(b.curve[static_cast<size_t>(k)])].push_back(b.curve_point[static_cast<size_t>(k)]);
    }
  }
  for (auto& br : breaks) {
    std::sort(br.begin(), br.end());
    br.erase(std::unique(br.begin(), br.end()), br.end());
  }
}

void Pipeline::build_nodes() {
  const CurveNetwork& net = result.network;
  // Nodes: one per breakpoint key; curve ends that meet (cycle joins, or within the join
  // tolerance) are one node whose position is that of its smallest key.
  keys.clear();
  for (size_t cv = 0; cv < n_curves; ++cv) {
    for (int p : breaks[cv]) keys.emplace_back(static_cast<int>(cv), p);
  }
  key_index.clear();
  for (size_t k = 0; k < keys.size(); ++k) key_index[keys[k]] = static_cast<int>(k);
  UnionFind uf(keys.size());
  auto end_key = [&](const CurveRef& r, bool at_end) {
    const int last = static_cast<int>(net.curves[static_cast<size_t>(r.curve)].points.size()) - 1;
    return std::make_pair(r.curve, (at_end != r.reversed) ? last : 0);
  };
  for (const Cycle& cyc : net.cycles) {
    for (size_t s = 0; s < cyc.size(); ++s) {
      uf.unite(key_index.at(end_key(cyc[s], true)), key_index.at(end_key(cyc[(s + 1) % cyc.size()], false)));
    }
  }
  // Curve ends within the tolerance of each other (sweep along x; deterministic).
  std::vector<int> ends;
  for (size_t k = 0; k < keys.size(); ++k) {
    const int last = static_cast<int>(net.curves[static_cast<size_t>(keys[k].first)].points.size()) - 1;
    if (keys[k].second == 0 || keys[k].second == last) ends.push_back(static_cast<int>(k));
  }
  auto pos = [&](int k) -> const Vec3& {
    return net.curves[static_cast<size_t>(keys[static_cast<size_t>(k)].first)]
        .points[static_cast<size_t>(keys[static_cast<size_t>(k)].second)];
  };
  std::sort(ends.begin(), ends.end(), [&](int a, int b) {
    return pos(a).x() != pos(b).x() ? pos(a).x() < pos(b).x() : a < b;
  });
  for (size_t a = 0; a < ends.size(); ++a) {
    for (size_t b = a + 1; b < ends.size() && pos(ends[b]).x() - pos(ends[a]).x() <= join_tol; ++b) {
      if ((pos(ends[b]) - pos(ends[a])).norm() <= join_tol) uf.unite(ends[a], ends[b]);
    }
  }
  std::vector<int> root_node(keys.size(), -1);
  key_node.assign(keys.size(), -1);
  for (size_t k = 0; k < keys.size(); ++k) {
    const size_t r = static_cast<size_t>(uf.find(static_cast<int>(k)));
    if (root_node[r] < 0) {
      root_node[r] = static_cast<int>(graph.nodes.size());
      graph.nodes.push_back(pos(static_cast<int>(r)));
    }
    key_node[k] = root_node[r];
  }
  for (int c = 0; c < n_cycles; ++c) {
    const CycleBoundary& b = boundary[static_cast<size_t>(c)];
    for (int k : segment_samples[static_cast<size_t>(c)]) {
      const auto it = key_index.find({b.curve[static_cast<size_t>(k)], b.curve_point[static_cast<size_t>(k)]});
      segment_vertices[static_cast<size_t>(c)].push_back(
          it == key_index.end() ? -1 : key_node[static_cast<size_t>(it->second)]);
    }
  }
}

void Pipeline::build_spans() {
  const CurveNetwork& net = result.network;
  // Spans: consecutive breakpoints of each curve.
  span_at.clear();  // (curve, first point) -> span
  for (size_t cv = 0; cv < n_curves; ++cv) {
    const auto& br = breaks[cv];
    for (size_t t = 0; t + 1 < br.size(); ++t) {
      Span sp;
      sp.curve = static_cast<int>(cv);
      sp.first_point = br[t];
      const Polyline3& pts = net.curves[cv].points;
      sp.points.assign(pts.begin() + br[t], pts.begin() + br[t + 1] + 1);
      sp.length = polyline_length(sp.points);
      sp.node = {key_node[static_cast<size_t>(key_index.at({static_cast<int>(cv), br[t]}))],
                 key_node[static_cast<size_t>(key_index.at({static_cast<int>(cv), br[t + 1]}))]};
      if (!(sp.length > 0)) {
        throw InvalidInput("/curves/" + std::to_string(cv) + "/points/" + std::to_string(br[t]),
                           "zero-length piece of curve between a corner and its neighbour");
      }
      span_at[{static_cast<int>(cv), br[t]}] = static_cast<int>(graph.spans.size());
      graph.spans.push_back(std::move(sp));
    }
  }
}

/// The spans along cycle c from boundary sample `from` to boundary sample `to`.
std::vector<SpanUse> Pipeline::walk(int c, int from, int to) const {
  const CurveNetwork& net = result.network;
  const CycleBoundary& b = boundary[static_cast<size_t>(c)];
  const int m = static_cast<int>(b.points.size());
  const int steps = static_cast<int>(b.step_start.size());
  std::vector<SpanUse> uses;
  int p = from;
  do {
    const int step = b.step[static_cast<size_t>(p)];
    const int next_start = b.step_start[static_cast<size_t>((step + 1) % steps)];
    int q = (p + 1) % m;
    while (q != next_start && !is_break(b.curve[static_cast<size_t>(q)], b.curve_point[static_cast<size_t>(q)])) {
      q = (q + 1) % m;
    }
    const int curve = b.curve[static_cast<size_t>(p)];
    const CurveRef& ref = net.cycles[static_cast<size_t>(c)][static_cast<size_t>(step)];
    const int last = static_cast<int>(net.curves[static_cast<size_t>(curve)].points.size()) - 1;
    const int a = b.curve_point[static_cast<size_t>(p)];
    const int e = q == next_start ? (ref.reversed ? 0 : last) : b.curve_point[static_cast<size_t>(q)];
    const int span = span_at.at({curve, std::min(a, e)});
    uses.push_back({span, a > e});
    p = q;
  } while (p != to);
  return uses;
}

/// The patches of cycle c's general layout: its boundary curves walk the spans, its interior
/// curves become new spans between new nodes.
void Pipeline::general_patches(int c) {
  const CycleBoundary& b = boundary[static_cast<size_t>(c)];
  const CycleLayout& l = *general[static_cast<size_t>(c)];
  std::vector<int> sample = layout_vertex_samples(l, b);
  for (int& k : sample)
    if (const auto it = merged_breaks[static_cast<size_t>(c)].find(k); it != merged_breaks[static_cast<size_t>(c)].end()) k = it->second;
  std::vector<int> vnode(l.vertices.size(), -1);
  for (size_t v = 0; v < l.vertices.size(); ++v) {
    if (sample[v] >= 0) {
      const size_t k = static_cast<size_t>(sample[v]);
      vnode[v] = key_node[static_cast<size_t>(key_index.at({b.curve[k], b.curve_point[k]}))];
    } else {
      vnode[v] = static_cast<int>(graph.nodes.size());
      graph.nodes.push_back(l.vertices[v]);
    }
  }
  std::vector<std::vector<SpanUse>> curve_uses(l.curves.size());
  for (size_t e = 0; e < l.curves.size(); ++e) {
    const int from = l.curve_ends[e][0], to = l.curve_ends[e][1];
    if (l.curve_segment[e] >= 0) {
      std::array<int, 2> ends{sample[static_cast<size_t>(from)], sample[static_cast<size_t>(to)]};
      if (holes.has_holes[static_cast<size_t>(c)]) ends = boundary_piece_range(b, ends[0], ends[1], polyline_length(l.curves[e]));
      curve_uses[e] = walk(c, ends[0], ends[1]);
    } else {
      Span sp;
      sp.points = l.curves[e];
      sp.node = {vnode[static_cast<size_t>(from)], vnode[static_cast<size_t>(to)]};
      sp.length = polyline_length(sp.points);
      curve_uses[e] = {{static_cast<int>(graph.spans.size()), false}};
      graph.spans.push_back(std::move(sp));
    }
  }
  for (const LayoutPatch& lp : l.patches) {
    PatchLayout patch;
    patch.cycle = c;
    for (int k = 0; k < 4; ++k) {
      std::vector<SpanUse> uses = curve_uses[static_cast<size_t>(lp.sides[k])];
      if (lp.reversed[k]) {
        std::reverse(uses.begin(), uses.end());
        for (SpanUse& u : uses) u.reversed = !u.reversed;
      }
      patch.sides[static_cast<size_t>(k)] = std::move(uses);
    }
    patches.push_back(std::move(patch));
  }
}

/// The layouters: a four-sided cycle is one patch, sides from corner to corner; other
/// cycles take the patches of their general layout (core/quad/cycle_layout.h).
void Pipeline::layout_patches() {
  patches.clear();
  for (int c = 0; c < n_cycles; ++c) {
    if (unsurfaced[static_cast<size_t>(c)]) continue;
    if (holes.is_hole[static_cast<size_t>(c)]) continue;
    const auto& corners = corner_samples[static_cast<size_t>(c)];
    if (general[static_cast<size_t>(c)]) {
      general_patches(c);
      continue;
    }
    PatchLayout patch;
    patch.cycle = c;
    for (int side = 0; side < 4; ++side) {
      patch.sides[static_cast<size_t>(side)] =
          walk(c, corners[static_cast<size_t>(side)], corners[static_cast<size_t>((side + 1) % 4)]);
    }
    patches.push_back(std::move(patch));
  }
}

/// Stage "layout": one interval count per span, equal on opposite sides of every patch
/// (thesis 3.3; core/quad/interval_assignment.h); `even`: sides left unequal differ by even
/// counts where CBC can make them (IntervalOptions::even_mismatch).
void Pipeline::assign_counts(bool even) {
  std::vector<int> minimum(graph.spans.size());
  std::vector<double> lengths(graph.spans.size());
  for (size_t s = 0; s < graph.spans.size(); ++s) {
    const double want = std::max(1.0, std::round(graph.spans[s].length / h));
    if (want > options.max_quads) {
      throw InvalidInput("/options/edge_length", "edge_length is too small for this network");
    }
    minimum[s] = static_cast<int>(want);
    lengths[s] = graph.spans[s].length;
  }
  auto side_sum = [](const std::vector<SpanUse>& side, const std::vector<int>& count) {
    double n = 0;
    for (const SpanUse& u : side) n += count[static_cast<size_t>(u.span)];
    return n;
  };
  {
    double estimate = 0;
    for (const PatchLayout& p : patches) {
      estimate += std::max(side_sum(p.sides[0], minimum), side_sum(p.sides[2], minimum)) *
                  std::max(side_sum(p.sides[1], minimum), side_sum(p.sides[3], minimum));
    }
    if (estimate > options.max_quads) {
      std::ostringstream msg;
      msg << "edge_length " << h << " would make about " << estimate << " quads (limit "
          << options.max_quads << ")";
      throw InvalidInput("/options/edge_length", msg.str());
    }
  }
  constraints.clear();
  for (const PatchLayout& p : patches) {
    for (int pair = 0; pair < 2; ++pair) {
      SumConstraint sc;
      for (int k = 0; k < 2; ++k) {
        for (const SpanUse& u : p.sides[static_cast<size_t>(pair + 2 * k)]) sc.sides[static_cast<size_t>(k)].push_back(u.span);
      }
      constraints.push_back(std::move(sc));
    }
  }
  IntervalOptions io = options.intervals;
  io.even_mismatch = even;
  counts = assign_intervals(minimum, lengths, constraints, io, deadline);
  {
    double total = 0;
    for (const PatchLayout& p : patches) {
      total += std::max(side_sum(p.sides[0], counts.count), side_sum(p.sides[2], counts.count)) *
               std::max(side_sum(p.sides[1], counts.count), side_sum(p.sides[3], counts.count));
    }
    if (total > options.max_quads) {
      throw InvalidInput("/options/edge_length", "edge_length is too small for this network");
    }
  }
}

/// Stage "meshing", first step: the span nodes, then every span sampled once.
void Pipeline::sample_spans() {
  PolyMesh& mesh = result.mesh;
  mesh.vertices = graph.nodes;
  // Every span sampled once: vertex ids and arc-length fractions from node[0] to node[1].
  span_ids.assign(graph.spans.size(), {});
  span_t.assign(graph.spans.size(), {});
  on_curve.clear();
  for (size_t s = 0; s < graph.spans.size(); ++s) {
    deadline.check("meshing");
    const Span& sp = graph.spans[s];
    const int n = counts.count[s];
    const Polyline3 pts = resample(sp.points, n);
    span_ids[s].push_back(sp.node[0]);
    span_t[s].push_back(0.0);
    for (int k = 1; k < n; ++k) {
      span_ids[s].push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back(pts[static_cast<size_t>(k)]);
      span_t[s].push_back(static_cast<double>(k) / n);
    }
    span_ids[s].push_back(sp.node[1]);
    span_t[s].push_back(1.0);
    if (sp.curve >= 0) {  // samples of input curves: fixed for untangle_folds below
      on_curve.resize(mesh.vertices.size(), 0);
      for (int v : span_ids[s]) on_curve[static_cast<size_t>(v)] = 1;
    }
  }
  violated.assign(constraints.size(), 0);
  for (int k : counts.violated) violated[static_cast<size_t>(k)] = 1;
}

/// The mesh vertex ids along each side of patch pi, their arc-length parameters, and the
/// side at input resolution.
Pipeline::PatchSides Pipeline::patch_sides(size_t pi) const {
  const PatchLayout& patch = patches[pi];
  PatchSides out;
  for (size_t side = 0; side < 4; ++side) {
    double offset = 0, side_len = 0;
    for (const SpanUse& u : patch.sides[side]) side_len += graph.spans[static_cast<size_t>(u.span)].length;
    for (const SpanUse& u : patch.sides[side]) {
      const size_t s = static_cast<size_t>(u.span);
      const Span& sp = graph.spans[s];
      const size_t n = span_ids[s].size();
      for (size_t k = out.ids[side].empty() ? 0 : 1; k < n; ++k) {
        const size_t kk = u.reversed ? n - 1 - k : k;
        out.ids[side].push_back(span_ids[s][kk]);
        const double t = u.reversed ? 1.0 - span_t[s][kk] : span_t[s][kk];
        out.par[side].push_back((offset + t * sp.length) / side_len);
      }
      for (size_t k = out.full[side].empty() ? 0 : 1; k < sp.points.size(); ++k) {
        out.full[side].push_back(u.reversed ? sp.points[sp.points.size() - 1 - k] : sp.points[k]);
      }
      offset += sp.length;
    }
    out.par[side].back() = 1.0;
  }
  return out;
}

/// A pair of opposite sides left unequal that no transition patch meshes: the coarser side
/// resampled on its own with the finer count (its vertices are then not shared: T-junctions).
void Pipeline::resample_unequal_sides(size_t pi, PatchSides& sides) {
  PolyMesh& mesh = result.mesh;
  for (size_t pair = 0; pair < 2; ++pair) {
    if (!violated[2 * pi + pair]) continue;
    const size_t a = pair, b = pair + 2;
    const size_t coarse = sides.ids[a].size() < sides.ids[b].size() ? a : b;
    const int n = static_cast<int>(std::max(sides.ids[a].size(), sides.ids[b].size())) - 1;
    const Polyline3 pts = resample(sides.full[coarse], n);
    const int first = sides.ids[coarse].front(), last = sides.ids[coarse].back();
    sides.ids[coarse].assign(1, first);
    sides.par[coarse].assign(1, 0.0);
    for (int k = 1; k < n; ++k) {
      sides.ids[coarse].push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.push_back(pts[static_cast<size_t>(k)]);
      sides.par[coarse].push_back(static_cast<double>(k) / n);
    }
    sides.ids[coarse].push_back(last);
    sides.par[coarse].push_back(1.0);
    on_curve.resize(mesh.vertices.size(), 0);  // a resampled side stays on its curve
    for (int v : sides.ids[coarse]) on_curve[static_cast<size_t>(v)] = 1;
  }
}

/// Patch pi meshed by `t` (its local boundary vertices are the sides' samples in loop order).
void Pipeline::add_transition_patch(size_t pi, const PatchSides& sides, const TransitionMesh& t) {
  PolyMesh& mesh = result.mesh;
  std::vector<int> id;
  id.reserve(static_cast<size_t>(t.boundary_count) + t.interior.size());
  for (size_t side = 0; side < 4; ++side)
    id.insert(id.end(), sides.ids[side].begin(), sides.ids[side].end() - 1);
  for (const Vec3& p : t.interior) {
    id.push_back(static_cast<int>(mesh.vertices.size()));
    mesh.vertices.push_back(p);
  }
  Patch out;
  out.cycle = patches[pi].cycle;
  out.first_face = static_cast<int>(mesh.faces.size());
  for (const auto& f : t.faces)
    mesh.faces.push_back({id[static_cast<size_t>(f[0])], id[static_cast<size_t>(f[1])], id[static_cast<size_t>(f[2])],
                          id[static_cast<size_t>(f[3])]});
  out.corners = {sides.ids[0].front(), sides.ids[1].front(), sides.ids[2].front(), sides.ids[3].front()};
  out.grid = {static_cast<int>(sides.ids[0].size()) - 1, static_cast<int>(sides.ids[1].size()) - 1};
  out.face_count = static_cast<int>(t.faces.size());
  out.transition = true;
  result.patches.push_back(out);
  transition_irregular[static_cast<size_t>(out.cycle)] += t.irregular_vertices;
}

/// The sides' mesh vertices and arc-length fractions as a Coons boundary.
CoonsBoundary Pipeline::coons_boundary(const PatchSides& sides) const {
  CoonsBoundary cb;
  for (size_t side = 0; side < 4; ++side) {
    for (int v : sides.ids[side]) cb.sides[side].push_back(result.mesh.vertices[static_cast<size_t>(v)]);
    cb.params[side] = sides.par[side];
  }
  return cb;
}

/// Patch pi meshed as a Coons grid on its sides' samples.
void Pipeline::add_grid_patch(size_t pi, const PatchSides& sides) {
  PolyMesh& mesh = result.mesh;
  const CoonsGrid grid = coons_patch(coons_boundary(sides));
  const int nu = grid.nu, nv = grid.nv;
  std::vector<int> gid(static_cast<size_t>((nu + 1) * (nv + 1)), -1);
  auto g = [&](int i, int j) -> int& { return gid[static_cast<size_t>(j * (nu + 1) + i)]; };
  for (int i = 0; i <= nu; ++i) {
    g(i, 0) = sides.ids[0][static_cast<size_t>(i)];
    g(i, nv) = sides.ids[2][static_cast<size_t>(nu - i)];
  }
  for (int j = 0; j <= nv; ++j) {
    g(nu, j) = sides.ids[1][static_cast<size_t>(j)];
    g(0, j) = sides.ids[3][static_cast<size_t>(nv - j)];
  }
  for (int j = 1; j < nv; ++j) {
    deadline.check("meshing");  // one patch may hold most of the mesh: check per row
    for (int i = 1; i < nu; ++i) {
      g(i, j) = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(grid.at(i, j));
    }
  }
  const int first_face = static_cast<int>(mesh.faces.size());
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) mesh.faces.push_back({g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)});
  }
  Patch out;
  out.cycle = patches[pi].cycle;
  out.corners = {g(0, 0), g(nu, 0), g(nu, nv), g(0, nv)};
  out.grid = {nu, nv};
  out.first_face = first_face;
  out.face_count = nu * nv;
  result.patches.push_back(out);
}

/// One patch: a Coons grid; a transition patch when one pair of its opposite sides was left
/// unequal by the interval assignment (thesis 3.3, second stage; transition_patch.h); a grid
/// over a resampled side, with T-junctions, when neither fits.
void Pipeline::mesh_patch(size_t pi) {
  deadline.check("meshing");
  PatchSides sides = patch_sides(pi);
  const bool unequal_u = violated[2 * pi] != 0, unequal_v = violated[2 * pi + 1] != 0;
  if (unequal_u != unequal_v && options.transition_patches) {
    if (const std::optional<TransitionMesh> t = transition_patch(coons_boundary(sides))) {
      add_transition_patch(pi, sides, *t);
      return;
    }
  }
  std::string reason = "transition patches off";
  if (options.transition_patches) {
    reason = unequal_u && unequal_v ? "both pairs unequal" : "too few rows";
    const size_t pair = unequal_u ? 0 : 1;
    if (reason == "too few rows" && (sides.ids[pair].size() + sides.ids[pair + 2].size()) % 2 != 0)
      reason = "odd mismatch";
  }
  if (unequal_u || unequal_v) record_unequal_sides(pi, sides, reason);
  resample_unequal_sides(pi, sides);
  add_grid_patch(pi, sides);
}

/// Records each pair of patch pi's opposite sides left unequal (before resample_unequal_sides
/// meshes its coarser side with the finer count): where it is, its counts and `reason`, why
/// no transition patch joins the pair (TJunctionSide::reason).
void Pipeline::record_unequal_sides(size_t pi, const PatchSides& sides, const std::string& reason) {
  static const std::map<std::string, std::string> why_no_transition = {
      {"transition patches off", "transition patches are off (QuadrangulateOptions::transition_patches)"},
      {"both pairs unequal", "no transition patch fits: both pairs of its opposite sides differ"},
      {"odd mismatch", "no transition patch fits: the difference is odd, and a quad mesh of a disc has an even boundary count"},
      {"too few rows", "no transition patch fits: the patch has too few rows between the two sides to absorb the difference"},
  };
  static const std::map<IntervalMethod, std::string> why_unequal = {
      {IntervalMethod::optimal, "no interval counts make the opposite sides of every patch equal (the integer program's optimum, thesis 3.3)"},
      {IntervalMethod::limited, "the integer program stopped on its node limit with them unequal (thesis 3.3)"},
      {IntervalMethod::greedy, "the greedy interval assignment (solver off) left them unequal"},
  };
  const int c = patches[pi].cycle;
  for (size_t pair = 0; pair < 2; ++pair) {
    if (!violated[2 * pi + pair]) continue;
    const size_t a = pair, b = pair + 2;
    const size_t coarse = sides.ids[a].size() < sides.ids[b].size() ? a : b;
    TJunctionSide t;
    t.cycle = c;
    t.patch = static_cast<int>(pi);
    t.side = static_cast<int>(coarse);
    for (const SpanUse& u : patches[pi].sides[coarse]) {
      const int cv = graph.spans[static_cast<size_t>(u.span)].curve;
      if (cv >= 0 && std::find(t.curves.begin(), t.curves.end(), cv) == t.curves.end()) t.curves.push_back(cv);
    }
    t.intervals = {static_cast<int>(sides.ids[coarse].size()) - 1,
                   static_cast<int>(std::max(sides.ids[a].size(), sides.ids[b].size())) - 1};
    t.reason = reason;
    std::ostringstream msg;
    msg << "sides " << a << " and " << b << " of a patch of cycle " << c << " have "
        << sides.ids[a].size() - 1 << " and " << sides.ids[b].size() - 1 << " intervals: "
        << why_unequal.at(counts.method) << "; " << why_no_transition.at(reason) << ". Side " << coarse
        << " is meshed with " << t.intervals[1] << " intervals on its own, so its vertices and its neighbour's ("
        << t.intervals[0] << " intervals) do not match";
    t.problem = msg.str();
    unequal_sides.push_back(std::move(t));
    unequal_side_points.push_back(sides.full[coarse]);
  }
}

void Pipeline::tidy_mesh() {
  PolyMesh& mesh = result.mesh;
  // Slightly folded quads (a dart at a patch corner of a coarse grid) are repaired by
  // smoothing the free vertices near them; vertices on input curves stay where they are.
  on_curve.resize(mesh.vertices.size(), 0);
  untangle_folds(mesh, on_curve, face_cycles());

  // Drop vertices no face uses (span samples replaced by a resampled side), keeping order.
  const bool skipped_any = std::any_of(unsurfaced.begin(), unsurfaced.end(), [](const auto& u) { return u.has_value(); });
  if (!counts.violated.empty() || skipped_any)
    drop_cycles(result, segment_vertices, std::vector<char>(static_cast<size_t>(n_cycles), 0));
}

/// Per mesh face: the cycle of the patch it belongs to, or -1.
std::vector<int> Pipeline::face_cycles() const {
  std::vector<int> out(result.mesh.faces.size(), -1);
  for (const Patch& p : result.patches) std::fill_n(out.begin() + p.first_face, p.face_count, p.cycle);
  return out;
}

/// Per cycle: whether some of its quads fold (core/mesh/quad_quality.h).
std::vector<char> Pipeline::folded_cycles() const {
  const std::vector<int> face_cycle = face_cycles();
  const std::vector<char> folded_face = folded_faces(result.mesh, face_cycle);
  std::vector<char> folded(static_cast<size_t>(n_cycles), 0);
  for (size_t f = 0; f < folded_face.size(); ++f)
    if (folded_face[f] && face_cycle[f] >= 0) folded[static_cast<size_t>(face_cycle[f])] = 1;
  return folded;
}

bool Pipeline::drop_folded_cycles() {
  // A cycle whose quads fold is never returned as if it were surfaced: a requested cycle is
  // Unsolvable at its pointer; a found one is left out and reported like one the layouter
  // could not surface (its layout does not fit the face).
  const std::vector<char> folded = folded_cycles();
  for (int c = 0; c < n_cycles; ++c) {
    if (!folded[static_cast<size_t>(c)]) continue;
    const std::string why = "its quads fold (a scaled Jacobian <= 0, or quads facing opposite ways): the quad layout found does not fit this face";
    if (!input.cycles.empty()) throw Unsolvable(cycle_where(c), "cycle " + std::to_string(c) + ": " + why);
    segment_samples[static_cast<size_t>(c)].clear();
    corner_samples[static_cast<size_t>(c)].clear();
    general[static_cast<size_t>(c)].reset();
    unsurfaced[static_cast<size_t>(c)] = std::make_pair(std::string("quads fold"), why);
  }
  const bool any = std::find(folded.begin(), folded.end(), 1) != folded.end();
  if (any) drop_cycles(result, segment_vertices, folded);
  return any;
}

/// Breakpoints, spans, patches, interval counts and mesh of the cycles not left out, from
/// scratch (the segmentation stays); `even` as for assign_counts().
void Pipeline::lay_out_and_mesh(bool even) {
  graph = SpanGraph{};
  result.mesh = PolyMesh{};
  result.patches.clear();
  transition_irregular.assign(static_cast<size_t>(n_cycles), 0);
  unequal_sides.clear();
  unequal_side_points.clear();
  on_curve.clear();
  for (auto& v : segment_vertices) v.clear();
  collect_breakpoints();
  build_nodes();
  build_spans();
  layout_patches();
  timer.done("segmentation");
  assign_counts(even);
  timer.done("layout");
  sample_spans();
  for (size_t pi = 0; pi < patches.size(); ++pi) mesh_patch(pi);
  tidy_mesh();
}

bool Pipeline::any_odd_mismatch() const {
  for (int k : counts.violated) {
    long long d = 0;
    for (int s : constraints[static_cast<size_t>(k)].sides[0]) d += counts.count[static_cast<size_t>(s)];
    for (int s : constraints[static_cast<size_t>(k)].sides[1]) d -= counts.count[static_cast<size_t>(s)];
    if (d % 2 != 0) return true;
  }
  return false;
}

/// Thesis 3.3, second stage (Ours in the detail): sides the interval assignment leaves
/// unequal are meshed as transition patches, which need an even difference. When some differ
/// by an odd count, the network is laid out again with even mismatches; when that makes
/// quads fold, the layout without them is kept (those sides keep their T-junctions).
void Pipeline::make_mismatches_even() {
  if (!options.transition_patches || !any_odd_mismatch()) return;
  lay_out_and_mesh(true);
  const std::vector<char> folded = folded_cycles();
  if (std::find(folded.begin(), folded.end(), 1) != folded.end()) lay_out_and_mesh(false);
}

/// The faces find_cycles traced and did not keep, as unsurfaced cycles after the others.
/// Not listed, as they add no face: the far side of a kept loop ("repeated"), and a loop
/// that turns right along curves that all bound kept cycles or listed faces (the open
/// border of the surface, e.g. the back of a lone flat loop).
void Pipeline::report_left_out_faces() {
  const CurveNetwork& net = result.network;
  std::vector<char> bounds_kept(net.curves.size(), 0);
  for (const Cycle& c : net.cycles)
    for (const CurveRef& r : c) bounds_kept[static_cast<size_t>(r.curve)] = 1;
  for (const LeftOutFace& f : left_out)
    if (f.reason != "repeated" && f.reason != "turns right")
      for (const CurveRef& r : f.curves) bounds_kept[static_cast<size_t>(r.curve)] = 1;
  for (const LeftOutFace& f : left_out) {
    if (f.reason == "repeated") continue;
    const bool border = f.reason == "turns right" &&
                        std::all_of(f.curves.begin(), f.curves.end(),
                                    [&](const CurveRef& r) { return bounds_kept[static_cast<size_t>(r.curve)] != 0; });
    if (border) continue;
    CycleReport rep;
    rep.curves = f.curves;
    for (const CurveRef& r : f.curves) {
      const Polyline3& pts = net.curves[static_cast<size_t>(r.curve)].points;
      for (size_t k = 0; k + 1 < pts.size(); ++k) rep.boundary.push_back(r.reversed ? pts[pts.size() - 1 - k] : pts[k]);
    }
    rep.segments = 0;
    rep.patches = 0;
    rep.surfaced = false;
    rep.reason = f.reason;
    rep.problem = f.detail;
    ++result.unsurfaced_cycles;
    ++result.left_out_faces;
    result.cycles.push_back(std::move(rep));
  }
}

/// Stage "meshing", last step: the per-cycle reports and the mesh's own checks.
void Pipeline::report() {
  const CurveNetwork& net = result.network;
  int irregular = 0;
  for (int c = 0; c < n_cycles; ++c) {
    CycleReport rep;
    rep.curves = net.cycles[static_cast<size_t>(c)];
    rep.boundary = boundary[static_cast<size_t>(c)].points;
    rep.segment_breaks = segment_samples[static_cast<size_t>(c)];
    rep.segment_vertices = segment_vertices[static_cast<size_t>(c)];
    if (const auto& u = unsurfaced[static_cast<size_t>(c)]) {
      rep.surfaced = false;
      rep.reason = u->first;
      rep.problem = u->second;
      ++result.unsurfaced_cycles;
    } else if (const auto& l = general[static_cast<size_t>(c)]) {
      rep.segments = l->segments();
      rep.pairs = l->pairs;
      rep.patches = static_cast<int>(l->patches.size());
      rep.irregular_vertices = l->irregular_vertices;
      rep.matching_cost = l->matching_cost;
      rep.fallback_layout = l->fallback;
      irregular += l->irregular_vertices;
    } else if (holes.is_hole[static_cast<size_t>(c)]) {
      rep.segments = 0;  // surfaced with its outer cycle, which reports the bridged layout
      rep.patches = 0;
    } else {
      rep.segments = 4;
      rep.pairs = {{0, 2}, {1, 3}};
      rep.patches = 1;
      rep.irregular_vertices = 0;
      rep.matching_cost = 0;  // the only pairing of four sides; nothing was matched
    }
    if (rep.surfaced) {
      rep.irregular_vertices += transition_irregular[static_cast<size_t>(c)];
      irregular += transition_irregular[static_cast<size_t>(c)];
    }
    result.cycles.push_back(std::move(rep));
  }
  result.transition_patches = static_cast<int>(
      std::count_if(result.patches.begin(), result.patches.end(), [](const Patch& p) { return p.transition; }));
  report_left_out_faces();
  if (!input.holes.empty()) {  // report the cycles as given, not their bridged pieces
    for (int c = 0; c < n_cycles; ++c) result.cycles[static_cast<size_t>(c)].curves = input.cycles[static_cast<size_t>(c)];
    result.network = input;
  }
  deadline.check("mesh checks");
  const MeshCheck check = check_mesh(result.mesh);
  result.t_junctions = check.t_junctions;
  report_t_junctions(check);
  result.watertight = check.watertight;
  result.irregular_vertices = irregular;
  result.min_scaled_jacobian = quad_quality(result.mesh).min;
}

/// The unequal sides of the cycles surfaced (Quadrangulation::t_junction_sides), with the
/// mesh check's T-junction vertices assigned to the side they lie on (distance to its input
/// samples within 1e-7 diagonals: both samplings of a side lie on its polyline), and per
/// cycle their count.
void Pipeline::report_t_junctions(const MeshCheck& check) {
  last_check_t_vertices = check.t_junction_vertices;
  std::vector<int> patch_index(patches.size(), -1);  // into result.patches (dropped cycles removed)
  int kept = 0;
  for (size_t pi = 0; pi < patches.size(); ++pi)
    if (!unsurfaced[static_cast<size_t>(patches[pi].cycle)]) patch_index[pi] = kept++;
  const double tol = 1e-7 * diagonal;
  std::vector<std::vector<int>> found(unequal_sides.size());
  for (int v : check.t_junction_vertices) {
    const Vec3& x = result.mesh.vertices[static_cast<size_t>(v)];
    for (size_t k = 0; k < unequal_sides.size(); ++k) {
      if (patch_index[static_cast<size_t>(unequal_sides[k].patch)] >= 0 && near_polyline(x, unequal_side_points[k], tol)) {
        found[k].push_back(v);
        break;
      }
    }
  }
  std::vector<char> attributed(result.mesh.vertices.size(), 0);
  for (const auto& f : found)
    for (int v : f) attributed[static_cast<size_t>(v)] = 1;
  for (size_t k = 0; k < unequal_sides.size(); ++k) {
    TJunctionSide t = unequal_sides[k];
    if (patch_index[static_cast<size_t>(t.patch)] < 0) continue;
    t.patch = patch_index[static_cast<size_t>(t.patch)];
    t.vertices = std::move(found[k]);
    std::erase_if(t.curves, [&](int cv) { return cv >= static_cast<int>(result.network.curves.size()); });
    result.cycles[static_cast<size_t>(t.cycle)].t_junctions += static_cast<int>(t.vertices.size());
    result.t_junction_sides.push_back(std::move(t));
  }
  report_unshared_t_junctions(attributed);
}

/// The mesh check's T-junction vertices on no unequal side, one entry per cycle (the cycle of
/// the first face using the vertex): boundaries of two cycles that run along each other on
/// curves they do not share (given cycles are not snapped), so their samplings differ.
void Pipeline::report_unshared_t_junctions(const std::vector<char>& attributed) {
  const std::vector<int> face_cycle = face_cycles();
  std::vector<int> vertex_cycle(result.mesh.vertices.size(), -1);
  for (size_t f = result.mesh.faces.size(); f-- > 0;)
    for (int v : result.mesh.faces[f]) vertex_cycle[static_cast<size_t>(v)] = face_cycle[f];
  std::map<int, TJunctionSide> by_cycle;
  for (int v : last_check_t_vertices) {
    if (attributed[static_cast<size_t>(v)] || vertex_cycle[static_cast<size_t>(v)] < 0) continue;
    TJunctionSide& t = by_cycle[vertex_cycle[static_cast<size_t>(v)]];
    t.cycle = vertex_cycle[static_cast<size_t>(v)];
    t.vertices.push_back(v);
  }
  const double tol = 1e-7 * diagonal;
  for (auto& [c, t] : by_cycle) {
    for (const CurveRef& r : result.network.cycles[static_cast<size_t>(c)]) {
      const Polyline3& line = result.network.curves[static_cast<size_t>(r.curve)].points;
      const bool holds = std::any_of(t.vertices.begin(), t.vertices.end(), [&](int v) {
        return near_polyline(result.mesh.vertices[static_cast<size_t>(v)], line, tol);
      });
      if (holds && std::find(t.curves.begin(), t.curves.end(), r.curve) == t.curves.end()) t.curves.push_back(r.curve);
    }
    t.reason = "unshared boundary";
    t.problem = std::to_string(t.vertices.size()) + " boundary vertices of cycle " + std::to_string(c) +
                " lie inside a boundary edge of another patch: the two boundaries run along each other on "
                "curves they do not share (a curve drawn twice, or touching without a junction), so their "
                "samplings do not match";
    result.cycles[static_cast<size_t>(c)].t_junctions += static_cast<int>(t.vertices.size());
    result.t_junction_sides.push_back(std::move(t));
  }
}

Quadrangulation quadrangulate_at_scale(const CurveNetwork& input, const QuadrangulateOptions& options,
                                       const Deadline& deadline) {
  Pipeline P(input, options, deadline);
  P.prepare_cycles();
  P.segment_cycles();
  P.locate_segment_starts();
  P.merge_breaks();
  P.lay_out_and_mesh();
  // A found cycle whose quads fold is left out, and the network is laid out again without
  // it: its breaks and interval constraints no longer bind its neighbours (they could leave
  // sides unequal: T-junctions).
  if (P.drop_folded_cycles()) {
    P.lay_out_and_mesh();
    P.drop_folded_cycles();
  }
  P.make_mismatches_even();
  P.report();
  P.timer.done("meshing");
  return std::move(P.result);
}

}  // namespace

}  // namespace sketchlift::quad
