// core/canvas/part_segmentation.cpp — thesis 4.3.
#include "core/canvas/part_segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/geometry/polyline2.h"
#include "core/geometry/segment_index2.h"
#include "core/sketch/curvature_extrema.h"
#include "core/sketch/gestalt_continuity.h"
#include "core/sketch/junctions.h"

namespace sketchlift::canvas {
namespace {

constexpr double kPi = 3.14159265358979323846;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Angle in (0, 2 pi].
double wrap_positive(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a <= 1e-12) a += 2 * kPi;
  return a;
}

/// 2D unit direction of a bone (head -> tail); +x for a bone seen end-on.
Vec2 bone_direction_2d(const Skeleton& s, int bone) {
  const Vec2 d = (s.tail(bone) - s.head(bone)).head<2>();
  const double n = d.norm();
  return n > 1e-12 ? Vec2(d / n) : Vec2(1, 0);
}

/// One sub-segment of a bone (thesis 4.3 "mini-bones"), between fractions k/count and
/// (k+1)/count of the bone.
struct MiniBone {
  int bone = 0;
  int k = 0;
  int count = 1;
  double depth = 0.0;
};

/// Half the angle (radians) from bone `bone`'s direction away from joint `joint` to the
/// next bone at that joint, turning toward side `sigma` (+1 left, -1 right): the joint
/// bisector of Fig. 4.7 d. Pi at a joint with no other bone (a terminal joint).
double bisector_half_angle(const Skeleton& s, int bone, bool at_head, int sigma) {
  const int joint = at_head ? s.bones[bone].parent : s.bones[bone].child;
  const Vec2 d = bone_direction_2d(s, bone);
  const Vec2 away = at_head ? d : Vec2(-d);
  const double rho = at_head ? -sigma : sigma;
  const double phi_a = std::atan2(away.y(), away.x());
  double best = 2 * kPi;
  auto consider = [&](int other_bone, const Vec2& dir) {
    if (other_bone == bone || dir.norm() < 1e-9) return;
    const double phi = std::atan2(dir.y(), dir.x());
    best = std::min(best, wrap_positive(rho * (phi - phi_a)));
  };
  const Vec2 pj = s.positions[joint].head<2>();
  if (s.parents[joint] >= 0)
    consider(s.bone_of_child[joint], s.positions[s.parents[joint]].head<2>() - pj);
  for (int c : s.children[joint]) consider(s.bone_of_child[c], s.positions[c].head<2>() - pj);
  return best / 2;
}

/// Per bone and side, the bisector half angles at its two joints.
struct BoneRays {
  double head[2] = {kPi / 2, kPi / 2};  ///< [sigma == +1 ? 0 : 1]
  double tail[2] = {kPi / 2, kPi / 2};
  bool terminal_tail = false;
};

int side_slot(int sigma) { return sigma > 0 ? 0 : 1; }

/// Ray direction at fraction f of the bone on side sigma: the joint bisector at the
/// joints, orthogonal in the middle third, blended over the end thirds (thesis 4.3
/// "Mini-joint bisector rays").
Vec2 ray_direction(const Vec2& d, const BoneRays& r, double f, int sigma) {
  const double third = 1.0 / 3.0;
  if (f < third) {
    const double w = f / third;
    const double angle = r.head[side_slot(sigma)] * (1 - w) + (kPi / 2) * w;
    return rotate(d, -sigma * angle);
  }
  if (f > 1 - third) {
    const double w = (1 - f) / third;
    const double angle = r.tail[side_slot(sigma)] * (1 - w) + (kPi / 2) * w;
    return rotate(Vec2(-d), sigma * angle);
  }
  return rotate(d, -sigma * kPi / 2);
}

struct Hit {
  int stroke = -1;
  int sample = -1;
  double s = 0.0;
  double t = 0.0;
  Vec2 point = Vec2::Zero();
};

/// The traversal state of one pass: the owner bone of every sample.
class Labeler {
 public:
  Labeler(const Drawing& drawing, const Skeleton& skeleton, const SegmentationOptions& options,
          std::vector<StrokeLabels>& strokes, const geometry::SegmentIndex2& index,
          const sketch::Junctions& junctions, double diagonal)
      : drawing_(drawing), s_(skeleton), o_(options), strokes_(strokes), index_(index),
        junctions_(junctions), diagonal_(diagonal) {}

  /// (bone, stroke) -> arc-length intervals the bone may no longer take (thesis 4.3 "taboo
  /// list"): the contour segment around a disassociated hit.
  std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> taboo;
  int t_snaps = 0;
  int rejections = 0;
  int rotated = 0;  ///< rays rotated off a crossing this pass

  void reset() {
    for (auto& st : strokes_) std::fill(st.bone.begin(), st.bone.end(), -1);
    t_snaps = 0;
    rotated = 0;
    hit_sum_.assign(s_.bone_count(), 0.0);
    hit_count_.assign(s_.bone_count(), 0);
  }

  /// Processes one mini-bone side. Returns false when an assignment was found
  /// inconsistent and a restart is needed (the taboo list grew).
  bool process(const MiniBone& m, const BoneRays& rays, int sigma, bool allow_restart) {
    const Vec2 d = bone_direction_2d(s_, m.bone);
    const Vec2 head = s_.head(m.bone).head<2>(), tail = s_.tail(m.bone).head<2>();
    const double f0 = double(m.k) / m.count, f1 = double(m.k + 1) / m.count;
    const Vec2 o0 = head + f0 * (tail - head), o1 = head + f1 * (tail - head);
    const bool tip = rays.terminal_tail && m.k + 1 == m.count;
    const std::optional<Hit> h0 =
        cast_uncrossed(m.bone, rays, f0, sigma, o0, ray_direction(d, rays, f0, sigma));
    const std::optional<Hit> h1 =
        tip ? cast(o1, d, m.bone)
            : cast_uncrossed(m.bone, rays, f1, sigma, o1, ray_direction(d, rays, f1, sigma));
    const double mini_len = std::max((o1 - o0).norm(), o_.min_mini_bone * diagonal_);
    for (const std::optional<Hit>* h : {&h0, &h1})
      if (h->has_value()) hit_sum_[m.bone] += (*h)->t, ++hit_count_[m.bone];
    if (!h0 && !h1) return true;  // B: occluded run
    // A: one contour, when the hits are as close along it as the rays' spread allows.
    if (h0 && h1 && h0->stroke == h1->stroke &&
        arc_between(*h0, *h1) <= std::max(4 * mini_len, 3 * (h0->point - h1->point).norm())) {
      claim(h0->stroke, h0->sample, h1->sample, m.bone);
      return true;
    }
    if (h0 && h1) {
      if (h0->stroke != h1->stroke) {
        if (snap_t_junction(*h0, *h1, m.bone, mini_len)) return true;  // C
        if (gestalt_join(*h0, *h1, m.bone, mini_len)) return true;     // D, continuous
      }
      ++rejections;
      const Hit& far = h0->t > h1->t ? *h0 : *h1;
      const Hit& near = h0->t > h1->t ? *h1 : *h0;
      if (allow_restart && add_taboo(m.bone, far)) return false;
      claim_around(near, m.bone, mini_len);
      return true;
    }
    claim_around(h0 ? *h0 : *h1, m.bone, mini_len);  // E: one side occluded
    return true;
  }

 private:
  /// Arc length between two hits on one stroke (the shorter way round a closed one).
  double arc_between(const Hit& a, const Hit& b) const {
    double d = std::abs(a.s - b.s);
    if (drawing_.closed[a.stroke]) d = std::min(d, strokes_[a.stroke].length - d);
    return d;
  }

  bool is_taboo(int bone, int stroke, double s) const {
    const auto it = taboo.find({bone, stroke});
    if (it == taboo.end()) return false;
    const double length = strokes_[stroke].length;
    for (const auto& [lo, hi] : it->second) {
      if (s >= lo && s <= hi) return true;
      if (drawing_.closed[stroke] && (s + length <= hi || s - length >= lo)) return true;
    }
    return false;
  }

  /// Forbids the contour segment around `far` to the bone; false when it already was.
  bool add_taboo(int bone, const Hit& far) {
    if (is_taboo(bone, far.stroke, far.s)) return false;
    const double w = o_.taboo_fraction * diagonal_;
    taboo[{bone, far.stroke}].push_back({far.s - w, far.s + w});
    return true;
  }

  /// Nearest sample of stroke i to arc length s.
  int sample_at(int i, double s) const {
    const std::vector<double>& ss = strokes_[i].samples.s;
    auto it = std::lower_bound(ss.begin(), ss.end(), s);
    if (it == ss.end()) {
      if (drawing_.closed[i] && strokes_[i].length - s < s - ss.back()) return 0;
      return static_cast<int>(ss.size()) - 1;
    }
    const int k = static_cast<int>(it - ss.begin());
    if (k > 0 && s - ss[k - 1] < ss[k] - s) return k - 1;
    return k;
  }

  /// True when sample k of stroke i lies inside a run mapped to another bone.
  bool foreign(int i, int k, int bone) const {
    const std::vector<int>& b = strokes_[i].bone;
    const int n = static_cast<int>(b.size());
    auto other = [&](int j) {
      if (drawing_.closed[i]) j = (j + n) % n;
      if (j < 0 || j >= n) return true;
      return b[j] >= 0 && b[j] != bone;
    };
    return other(k) && other(k - 1) && other(k + 1);
  }

  /// The first ray hit on a contour not mapped to a shallower bone and not taboo. A hit
  /// farther than plausible_factor times the bone's mean hit distance so far is no hit:
  /// the ray has left the part through an occluded gap (Ours; it keeps a lone far hit,
  /// scenario E, from claiming another part's outline).
  std::optional<Hit> cast(const Vec2& o, const Vec2& dir, int bone) const {
    double reach = o_.ray_reach * diagonal_;
    if (hit_count_[bone] >= 2)
      reach = std::min(reach, o_.plausible_factor * hit_sum_[bone] / hit_count_[bone]);
    for (const geometry::PolylineHit& h : index_.ray_hits(o, dir.normalized(), reach)) {
      if (is_taboo(bone, h.polyline, h.s)) continue;
      const int k = sample_at(h.polyline, h.s);
      if (foreign(h.polyline, k, bone)) continue;
      return Hit{h.polyline, k, h.s, h.t, h.point};
    }
    return std::nullopt;
  }

  /// True when the ray piece from o along unit dir up to distance t crosses another bone's
  /// 2D segment or the given segment [q0, q1], past the ray's origin.
  bool crosses(const Vec2& o, const Vec2& dir, double t, int bone, const Vec2& q0,
               const Vec2& q1) const {
    const double eps = 1e-6 * diagonal_;
    auto hits = [&](const Vec2& a, const Vec2& b) {
      const std::optional<geometry::RayHit> h = geometry::ray_segment(o, dir, a, b);
      return h && h->t > eps && h->t <= t;
    };
    for (int b = 0; b < s_.bone_count(); ++b)
      if (b != bone && hits(s_.head(b).head<2>(), s_.tail(b).head<2>())) return true;
    return (q1 - q0).norm() > eps && hits(q0, q1);
  }

  /// A ray cast from fraction f of the bone, rotated away from the bone's other joint in
  /// steps of rotation_step_degrees while it crosses another bone or the bisector ray of
  /// the bone's other joint on the same side before reaching its contour (thesis 4.3,
  /// Fig. 4.7 e: crossing bisectors are rotated in opposite directions). Keeps the
  /// unrotated ray when no rotation within max_rotation_degrees uncrosses it.
  std::optional<Hit> cast_uncrossed(int bone, const BoneRays& rays, double f, int sigma,
                                    const Vec2& o, const Vec2& dir) {
    const std::optional<Hit> first = cast(o, dir, bone);
    const Vec2 d = bone_direction_2d(s_, bone);
    const bool head_end = f <= 0.5;
    // The other joint's bisector ray out to ray_reach, past its own hit: a ray that skipped
    // the contours of nearer bones must not reach across it either.
    const Vec2 q0 = head_end ? s_.tail(bone).head<2>() : s_.head(bone).head<2>();
    const bool tip = head_end && rays.terminal_tail;
    const Vec2 qdir = tip ? d : ray_direction(d, rays, head_end ? 1.0 : 0.0, sigma);
    const double reach = o_.ray_reach * diagonal_;
    const Vec2 q1 = q0 + reach * qdir.normalized();
    const Vec2 u = dir.normalized();
    if (!crosses(o, u, first ? first->t : reach, bone, q0, q1)) return first;
    const double step = o_.rotation_step_degrees * kPi / 180.0;
    const int steps = static_cast<int>(o_.max_rotation_degrees / o_.rotation_step_degrees + 1e-9);
    for (int k = 1; k <= steps; ++k) {
      const Vec2 r = rotate(u, (head_end ? -sigma : sigma) * k * step);
      const std::optional<Hit> h = cast(o, r, bone);
      if (!crosses(o, r, h ? h->t : reach, bone, q0, q1)) {
        ++rotated;
        return h;
      }
    }
    return first;
  }

  /// Maps the unmapped samples from k0 to k1 (the shorter way round a closed stroke).
  void claim(int i, int k0, int k1, int bone) {
    std::vector<int>& b = strokes_[i].bone;
    const int n = static_cast<int>(b.size());
    if (k0 > k1) std::swap(k0, k1);
    if (drawing_.closed[i] && k1 - k0 > n / 2) {
      for (int k = k1; k != k0; k = (k + 1) % n)
        if (b[k] < 0) b[k] = bone;
      if (b[k0] < 0) b[k0] = bone;
      return;
    }
    for (int k = k0; k <= k1; ++k)
      if (b[k] < 0) b[k] = bone;
  }

  /// Maps +-half a mini-bone of arc around a lone hit (scenario E).
  void claim_around(const Hit& h, int bone, double mini_len) {
    const int k0 = sample_at(h.stroke, h.s - mini_len / 2);
    const int k1 = sample_at(h.stroke, h.s + mini_len / 2);
    claim(h.stroke, std::min(k0, h.sample), h.sample, bone);
    claim(h.stroke, h.sample, std::max(k1, h.sample), bone);
  }

  /// Scenario C: the two hits are next to a T-junction between their strokes; the
  /// occluding stroke (the bar) is mapped from its hit to the junction.
  bool snap_t_junction(const Hit& a, const Hit& b, int bone, double mini_len) {
    const double reach = o_.t_junction_reach * mini_len + junctions_.tolerance;
    for (const sketch::TJunction& t : junctions_.t_junctions) {
      const bool ab = t.stem.stroke == a.stroke && t.bar == b.stroke;
      const bool ba = t.stem.stroke == b.stroke && t.bar == a.stroke;
      if (!ab && !ba) continue;
      if ((t.point - a.point).norm() > reach + (a.point - b.point).norm() ||
          (t.point - b.point).norm() > reach + (a.point - b.point).norm())
        continue;
      const Hit& bar = ab ? b : a;
      claim(bar.stroke, bar.sample, sample_at(bar.stroke, t.bar_s), bone);
      ++t_snaps;
      return true;
    }
    return false;
  }

  /// Scenario D: hits on two strokes whose facing ends pass the Gestalt test are both
  /// mapped, each from its hit to that end.
  bool gestalt_join(const Hit& a, const Hit& b, int bone, double mini_len) {
    if (drawing_.closed[a.stroke] || drawing_.closed[b.stroke]) return false;
    const double limit = std::max(4 * mini_len, 0.05 * diagonal_);
    auto arc_to = [&](const Hit& h, bool at_end) {
      return at_end ? strokes_[h.stroke].length - h.s : h.s;
    };
    auto claim_to_end = [&](const Hit& h, bool at_end) {
      claim(h.stroke, h.sample, at_end ? static_cast<int>(strokes_[h.stroke].bone.size()) - 1 : 0, bone);
    };
    // Strokes meeting end to end are one drawn contour (scenario A across a chain break).
    for (const sketch::EndJoin& j : junctions_.end_joins) {
      const bool ab = j.a.stroke == a.stroke && j.b.stroke == b.stroke;
      const bool ba = j.a.stroke == b.stroke && j.b.stroke == a.stroke;
      if (!ab && !ba) continue;
      const bool end_a = ab ? j.a.at_end : j.b.at_end, end_b = ab ? j.b.at_end : j.a.at_end;
      // Either both hits lie near the join, or the arc through it is as short as scenario
      // A allows on one stroke (a terminal bone's tip ray and side ray on the two strokes
      // of a head outline).
      const double through = arc_to(a, end_a) + arc_to(b, end_b);
      const bool near_join = arc_to(a, end_a) <= limit && arc_to(b, end_b) <= limit;
      if (!near_join && through > std::max(4 * mini_len, 3 * (a.point - b.point).norm())) continue;
      claim_to_end(a, end_a);
      claim_to_end(b, end_b);
      return true;
    }
    auto facing_end = [&](const Hit& h, const Hit& other, bool& at_end) {
      const Polyline2& line = drawing_.strokes[h.stroke];
      at_end = (line.back() - other.point).norm() < (line.front() - other.point).norm();
      const double arc = at_end ? strokes_[h.stroke].length - h.s : h.s;
      return arc <= limit;
    };
    bool end_a = false, end_b = false;
    if (!facing_end(a, b, end_a) || !facing_end(b, a, end_b)) return false;
    const double tangent = 0.02 * diagonal_;
    const sketch::EndFrame fa = sketch::end_frame(drawing_.strokes[a.stroke], end_a, tangent);
    const sketch::EndFrame fb = sketch::end_frame(drawing_.strokes[b.stroke], end_b, tangent);
    if (!sketch::gestalt_continuous(fa.point, fa.outward, fb.point, fb.outward, o_.gestalt_degrees))
      return false;
    const int na = static_cast<int>(strokes_[a.stroke].bone.size());
    const int nb = static_cast<int>(strokes_[b.stroke].bone.size());
    claim(a.stroke, a.sample, end_a ? na - 1 : 0, bone);
    claim(b.stroke, b.sample, end_b ? nb - 1 : 0, bone);
    return true;
  }

  const Drawing& drawing_;
  const Skeleton& s_;
  const SegmentationOptions& o_;
  std::vector<StrokeLabels>& strokes_;
  const geometry::SegmentIndex2& index_;
  const sketch::Junctions& junctions_;
  double diagonal_;
  std::vector<double> hit_sum_;  ///< per bone: summed distance of its ray hits this pass
  std::vector<int> hit_count_;
};

std::vector<MiniBone> mini_bones(const Skeleton& s, const SegmentationOptions& o, double diagonal) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < s.bone_count(); ++b) shortest = std::min(shortest, s.length(b));
  const double step = std::max(o.mini_bone_fraction * shortest, o.min_mini_bone * diagonal);
  std::vector<MiniBone> out;
  for (int b = 0; b < s.bone_count(); ++b) {
    const int count = std::max(1, static_cast<int>(std::ceil(s.length(b) / step - 1e-9)));
    for (int k = 0; k < count; ++k) {
      const double f = (k + 0.5) / count;
      out.push_back({b, k, count, s.head(b).z() * (1 - f) + s.tail(b).z() * f});
    }
  }
  // Near to far (smaller z is nearer the viewer); ties by bone, then along it.
  std::stable_sort(out.begin(), out.end(),
                   [](const MiniBone& a, const MiniBone& b) { return a.depth < b.depth; });
  return out;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// A stroke no ray reached goes to the bone nearest in 2D (by the majority of its
/// samples) when that bone is within reach; otherwise no bone can claim it.
void claim_unreached_stroke(StrokeLabels& st, int stroke, const Skeleton& s, double reach) {
  std::vector<int> votes(s.bone_count(), 0);
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec2& p : st.samples.points) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int b = 0; b < s.bone_count(); ++b) {
      const double dist = point_segment_distance(p, s.head(b).head<2>(), s.tail(b).head<2>());
      if (dist < best_d) best_d = dist, best = b;
    }
    nearest = std::min(nearest, best_d);
    ++votes[best];
  }
  if (nearest > reach)
    throw InvalidInput("/drawing/strokes/" + std::to_string(stroke),
                       "no bone can claim stroke " + std::to_string(stroke) +
                           ": it lies farther than " + std::to_string(reach) +
                           " drawing units from every bone");
  const int bone = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  std::fill(st.bone.begin(), st.bone.end(), bone);
}

/// Splits every unmapped run between the mapped samples on either side (thesis 4.3, last
/// paragraph). Returns the number of samples filled.
int fill_unmapped(StrokeLabels& st, bool closed) {
  std::vector<int>& b = st.bone;
  const int n = static_cast<int>(b.size());
  const std::vector<int> before = b;
  int filled = 0;
  for (int k = 0; k < n; ++k) {
    if (before[k] >= 0) continue;
    int back = -1, ahead = -1, db = 0, da = 0;
    for (int j = 1; j < n; ++j) {
      int q = k - j;
      if (closed) q = (q + n) % n;
      if (q < 0) break;
      if (before[q] >= 0) { back = before[q]; db = j; break; }
    }
    for (int j = 1; j < n; ++j) {
      int q = k + j;
      if (closed) q %= n;
      if (q >= n) break;
      if (before[q] >= 0) { ahead = before[q]; da = j; break; }
    }
    b[k] = back < 0 ? ahead : ahead < 0 ? back : (db <= da ? back : ahead);
    ++filled;
  }
  return filled;
}

/// Moves each boundary between two bones along its stroke to the strongest curvature
/// extremum within the slide window, without crossing a neighbouring boundary
/// (Fig. 4.7 f). Returns the number of boundaries moved.
int slide_boundaries(StrokeLabels& st, const Polyline2& line, bool closed, const Skeleton& s,
                     const SegmentationOptions& o) {
  const int n = static_cast<int>(st.bone.size());
  if (n < 3) return 0;
  const std::vector<sketch::CurvatureExtremum> extrema = sketch::curvature_extrema(line, closed);
  if (extrema.empty()) return 0;
  std::vector<int>& b = st.bone;
  const auto& ss = st.samples.s;
  int moved = 0;
  const int last = closed ? n : n - 1;
  for (int k = 0; k < last; ++k) {
    const int k2 = (k + 1) % n;
    if (b[k] == b[k2]) continue;
    const int left = b[k], right = b[k2];
    // Extent of the two runs meeting here.
    int lo = k, hi = k2, steps = 0;
    while (steps < n && b[(lo - 1 + n) % n] == left && (closed || lo > 0)) lo = (lo - 1 + n) % n, ++steps;
    steps = 0;
    while (steps < n && b[(hi + 1) % n] == right && (closed || hi < n - 1)) hi = (hi + 1) % n, ++steps;
    if (!closed && (lo > k || hi < k2)) continue;
    const double window =
        o.slide_fraction * std::min(s.length_2d(left), s.length_2d(right));
    const double s_boundary = 0.5 * (ss[k] + (k2 == 0 ? st.length : ss[k2]));
    const sketch::CurvatureExtremum* best = nullptr;
    for (const auto& e : extrema) {
      double ds = e.s - s_boundary;
      if (closed) ds = std::remainder(ds, st.length);
      if (std::abs(ds) > window) continue;
      if (!best || std::abs(e.turn) > std::abs(best->turn)) best = &e;
    }
    if (!best) continue;
    // Relabel between the boundary and the extremum, staying inside [lo, hi].
    double ds = best->s - s_boundary;
    if (closed) ds = std::remainder(ds, st.length);
    int changed = 0;
    if (ds > 0) {
      for (int q = k2; q != hi; q = (q + 1) % n) {
        double dq = ss[q] - s_boundary;
        if (closed) dq = std::remainder(dq, st.length);
        if (dq > ds) break;
        b[q] = left, ++changed;
      }
    } else {
      for (int q = k; q != lo; q = (q - 1 + n) % n) {
        double dq = ss[q] - s_boundary;
        if (closed) dq = std::remainder(dq, st.length);
        if (dq < ds) break;
        b[q] = right, ++changed;
      }
    }
    if (changed > 0) ++moved, k += ds > 0 ? changed : 0;
  }
  return moved;
}

Side geometric_side(const Skeleton& s, int bone, const Vec2& p) {
  const Vec2 h = s.head(bone).head<2>(), t = s.tail(bone).head<2>();
  const Vec2 d = bone_direction_2d(s, bone);
  const double along = (p - h).dot(d);
  const int child = s.bones[bone].child;
  if (s.children[child].empty() && along > (t - h).norm()) return Side::tip;
  const int parent = s.bones[bone].parent;
  if (s.parents[parent] < 0 && s.children[parent].size() == 1 && along < 0) return Side::tip;
  return cross2(d, p - h) < 0 ? Side::left : Side::right;
}

std::vector<ContourPiece> pieces_of(const std::vector<StrokeLabels>& strokes,
                                    const std::vector<bool>& closed) {
  std::vector<ContourPiece> out;
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
    const StrokeLabels& st = strokes[i];
    const int n = static_cast<int>(st.bone.size());
    auto boundary_s = [&](int k) {  // arc between sample k-1 and k
      if (k <= 0) return closed[i] ? 0.5 * (st.samples.s[n - 1] + st.length) - st.length : 0.0;
      if (k >= n) return st.length;
      return 0.5 * (st.samples.s[k - 1] + st.samples.s[k]);
    };
    int start = 0;
    for (int k = 1; k <= n; ++k) {
      if (k < n && st.bone[k] == st.bone[start] && st.side[k] == st.side[start]) continue;
      const double from = std::max(0.0, boundary_s(start)), to = boundary_s(k);
      if (to > from) out.push_back({i, from / st.length, to / st.length, st.bone[start], st.side[start]});
      start = k;
    }
    // A closed stroke's first and last pieces of one label are one run through the seam;
    // they stay two pieces so that from < to holds for each.
  }
  return out;
}

}  // namespace

int bone_at(const PartSegmentation& segmentation, int stroke, double s) {
  const StrokeLabels& st = segmentation.strokes.at(stroke);
  const std::vector<double>& ss = st.samples.s;
  auto it = std::lower_bound(ss.begin(), ss.end(), s);
  int k = static_cast<int>(it - ss.begin());
  if (k >= static_cast<int>(ss.size())) k = static_cast<int>(ss.size()) - 1;
  else if (k > 0 && s - ss[k - 1] < ss[k] - s) k = k - 1;
  return st.bone[k];
}

const char* side_name(Side side) {
  switch (side) {
    case Side::left: return "left";
    case Side::right: return "right";
    case Side::tip: return "tip";
  }
  return "left";
}

PartSegmentation segment_parts(const Drawing& drawing, const Skeleton& skeleton,
                               const SegmentationOptions& options, const Deadline* deadline) {
  const Rect2 box = bounding_box(drawing);
  const double diagonal = std::max(std::hypot(box.width, box.height), 1e-9);
  PartSegmentation out;
  out.sample_spacing = options.sample_spacing * diagonal;
  out.strokes.resize(drawing.strokes.size());
  for (std::size_t i = 0; i < drawing.strokes.size(); ++i) {
    StrokeLabels& st = out.strokes[i];
    st.samples = geometry::resample(drawing.strokes[i], out.sample_spacing, drawing.closed[i]);
    st.length = geometry::length(drawing.strokes[i], drawing.closed[i]);
    st.bone.assign(st.samples.points.size(), -1);
  }
  const geometry::SegmentIndex2 index(drawing.strokes, drawing.closed);
  const sketch::Junctions junctions = sketch::find_junctions(drawing);

  std::vector<BoneRays> rays(skeleton.bone_count());
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    for (int sigma : {+1, -1}) {
      rays[b].head[side_slot(sigma)] = bisector_half_angle(skeleton, b, true, sigma);
      rays[b].tail[side_slot(sigma)] = bisector_half_angle(skeleton, b, false, sigma);
    }
    rays[b].terminal_tail = skeleton.children[skeleton.bones[b].child].empty();
  }
  const std::vector<MiniBone> order = mini_bones(skeleton, options, diagonal);
  out.mini_bones = static_cast<int>(order.size());

  Labeler labeler(drawing, skeleton, options, out.strokes, index, junctions, diagonal);
  for (int pass = 0;; ++pass) {
    labeler.reset();
    const bool allow_restart = pass < options.max_restarts;
    bool consistent = true;
    for (const MiniBone& m : order) {
      if (deadline) deadline->check("segmentation");
      for (int sigma : {+1, -1})
        if (!labeler.process(m, rays[m.bone], sigma, allow_restart)) {
          consistent = false;
          break;
        }
      if (!consistent) break;
    }
    if (consistent) break;
    ++out.restarts;
  }
  out.t_snaps = labeler.t_snaps;
  out.gestalt_rejections = labeler.rejections;
  out.rotated_rays = labeler.rotated;

  const double reach = options.ray_reach * diagonal;
  for (std::size_t i = 0; i < out.strokes.size(); ++i) {
    StrokeLabels& st = out.strokes[i];
    if (std::all_of(st.bone.begin(), st.bone.end(), [](int b) { return b < 0; }))
      claim_unreached_stroke(st, static_cast<int>(i), skeleton, reach);
    out.filled_samples += fill_unmapped(st, drawing.closed[i]);
    out.slid_boundaries += slide_boundaries(st, drawing.strokes[i], drawing.closed[i], skeleton, options);
    st.side.resize(st.bone.size());
    for (std::size_t k = 0; k < st.bone.size(); ++k)
      st.side[k] = geometric_side(skeleton, st.bone[k], st.samples.points[k]);
  }
  out.pieces = pieces_of(out.strokes, drawing.closed);
  return out;
}

}  // namespace sketchlift::canvas
