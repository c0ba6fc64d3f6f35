// core/gesture/pose_3d.cpp
#include "core/gesture/pose_3d.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "core/solve/quadratic_program.h"
#include "core/solve/sparse_interior_point.h"

namespace sketchlift::gesture {
namespace {

Eigen::Matrix3d rotation_of(const Eigen::Matrix4d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m.topLeftCorner<3, 3>(),
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1.0;
    r = u * svd.matrixV().transpose();
  }
  return r;
}

/// Rows of -[r]x (the derivative of omega x r with respect to omega).
Eigen::Matrix3d minus_cross(const Vec3& r) {
  Eigen::Matrix3d m;
  m << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  return m;
}

struct Bone {
  int child = 0, parent = 0;
  double length = 0.0;  ///< drawing units
  Vec2 drawn = Vec2::Zero();
  double w_v = 1.0;     ///< eq. 5.7
};

/// A mirror pair of bones (indices into Setup::bones) and the nodes whose difference is the
/// normal of their symmetry plane (the roots of the two mirror subtrees).
struct MirrorBones {
  int a = 0, b = 0;
  int plane_a = 0, plane_b = 0;
};

/// Two non-adjacent nodes whose drawn circles touch: |z_i - z_j| <= bound.
struct Contact {
  int i = 0, j = 0;
  double bound = 0.0;
};

/// A joint attracted toward its limb's 2D spline: x(node) - x(base) -> offset.
struct SplineTarget {
  int node = 0, base = 0;
  Vec2 offset = Vec2::Zero();
  double weight = 0.0;
};

/// The problem's fixed data: bones, parallel pairs, variables.
struct Setup {
  std::vector<Bone> bones;
  std::vector<std::pair<int, int>> parallel;  ///< indices into bones
  std::vector<MirrorBones> mirror;            ///< candidate symmetric pairs
  std::vector<MirrorBones> symmetric;         ///< detected in 3D, enforced (post-process)
  std::vector<Contact> contacts;
  std::vector<SplineTarget> spline;
  std::vector<int> var;                       ///< node -> first variable, -1 when not rotated
  std::vector<std::vector<int>> ancestors;    ///< node -> strict ancestors (all rotated)
  int variables = 0;
  double mean_length = 1.0;
};

/// Mirror bone pairs from the skeleton's mirror-symmetric subtrees (5.5.4), each with the
/// roots of its subtrees as the plane's normal; subtrees nested in a mirrored limb (fingers
/// of one hand) are skipped. The roots' own bones define the plane and are not paired.
void add_mirror_pairs(const GestureSkeleton& s, Setup& st) {
  std::vector<char> mirrored(s.nodes(), 0);
  for (const auto& g : s.symmetric_groups)
    for (auto [a, b] : g) mirrored[a] = mirrored[b] = 1;
  for (const auto& g : s.symmetric_groups) {
    if (g.empty()) continue;
    const auto [ra, rb] = g.front();
    const int p = s.node_parent[ra];
    if (p >= 0 && mirrored[p]) continue;
    for (size_t k = 1; k < g.size(); ++k) st.mirror.push_back({g[k].first - 1, g[k].second - 1, ra, rb});
  }
}

/// Contacts (5.7): nodes more than two bones apart (not mirror partners, whose overlap in a
/// side view is an occlusion) whose drawn circles overlap may differ in depth by no more
/// than keeps them touching: |z_i - z_j| <= sqrt((r_i + r_j)^2 - d_2D^2).
void add_contacts(const Pose3dInput& in, Setup& st) {
  const GestureSkeleton& s = *in.skeleton;
  std::vector<int> partner(s.nodes(), -1);
  for (const auto& g : s.symmetric_groups)
    for (auto [a, b] : g) { partner[a] = b; partner[b] = a; }
  auto near_in_tree = [&](int i, int j) {
    const int pi = s.node_parent[i], pj = s.node_parent[j];
    if (pi == j || pj == i || (pi >= 0 && pi == pj)) return true;
    return (pi >= 0 && s.node_parent[pi] == j) || (pj >= 0 && s.node_parent[pj] == i);
  };
  for (int i = 0; i < s.nodes(); ++i)
    for (int j = i + 1; j < s.nodes(); ++j) {
      if (partner[i] == j || near_in_tree(i, j)) continue;
      const double r = in.radius[i] + in.radius[j];
      const double d = (in.embedding[i] - in.embedding[j]).norm();
      if (d < r) st.contacts.push_back({i, j, std::sqrt(r * r - d * d)});
    }
}

/// Smoothness (5.7, after Guay et al.): each limb (a branchless chain from the root or a
/// branch node to a leaf or the next branch node, at least 4 nodes) gets a least-squares
/// quadratic x(t), y(t) over its normalised 2D chord length; when every joint lies within
/// half its radius of it, the joints are attracted to their spline locations (relative to
/// the chain's first node, since the pose is found up to translation).
void add_spline_targets(const Pose3dInput& in, const Pose3dOptions& o, Setup& st) {
  const GestureSkeleton& s = *in.skeleton;
  const double w = o.smooth_weight / (st.mean_length * st.mean_length);
  for (int c0 = 0; c0 < s.nodes(); ++c0) {
    if (c0 != s.root && s.node_children[c0].size() < 2) continue;
    for (int first : s.node_children[c0]) {
      std::vector<int> chain{c0, first};
      while (s.node_children[chain.back()].size() == 1) chain.push_back(s.node_children[chain.back()][0]);
      const int m = static_cast<int>(chain.size());
      if (m < 4) continue;
      std::vector<double> t(m, 0.0);
      for (int k = 1; k < m; ++k) t[k] = t[k - 1] + (in.embedding[chain[k]] - in.embedding[chain[k - 1]]).norm();
      if (t.back() <= 0) continue;
      Eigen::MatrixXd a(m, 3), b(m, 2);
      for (int k = 0; k < m; ++k) {
        const double u = t[k] / t.back();
        a.row(k) << 1.0, u, u * u;
        b.row(k) = in.embedding[chain[k]].transpose();
      }
      const Eigen::MatrixXd coef = a.colPivHouseholderQr().solve(b);
      const Eigen::MatrixXd fit = a * coef;
      bool close = true;
      for (int k = 0; k < m && close; ++k)
        close = (fit.row(k).transpose() - in.embedding[chain[k]]).norm() <= 0.5 * in.radius[chain[k]];
      if (!close) continue;
      for (int k = 1; k < m; ++k)
        st.spline.push_back({chain[k], c0, (fit.row(k) - fit.row(0)).transpose(), w});
    }
  }
}

Setup make_setup(const Pose3dInput& in, const Pose3dOptions& o) {
  const GestureSkeleton& s = *in.skeleton;
  Setup st;
  st.var.assign(s.nodes(), -1);
  for (int n = 0; n < s.nodes(); ++n)
    if (!s.node_children[n].empty()) {
      st.var[n] = st.variables;
      st.variables += 3;
    }
  st.ancestors.resize(s.nodes());
  for (int n = 1; n < s.nodes(); ++n) {
    st.ancestors[n] = st.ancestors[s.node_parent[n]];
    st.ancestors[n].push_back(s.node_parent[n]);
  }
  double f_sum = 0.0, l_sum = 0.0;
  for (int n = 1; n < s.nodes(); ++n) {
    Bone b;
    b.child = n;
    b.parent = s.node_parent[n];
    b.length = std::max(s.node_length[n] * in.scale, 1e-9);
    b.drawn = in.embedding[n] - in.embedding[b.parent];
    f_sum += b.drawn.norm() / b.length;
    l_sum += b.length;
    st.bones.push_back(b);
  }
  st.mean_length = l_sum / std::max<size_t>(1, st.bones.size());
  const double f_avg = f_sum / std::max<size_t>(1, st.bones.size());
  for (Bone& b : st.bones) {
    const double f = b.drawn.norm() / b.length;
    b.w_v = o.foreshortening_weight *
            (f < f_avg ? std::exp(-(f - f_avg) * (f - f_avg) / (2 * o.sigma_f * o.sigma_f)) : 1.0);
  }
  const double cos_par = std::cos(o.parallel_degrees * M_PI / 180.0);
  for (size_t a = 0; a < st.bones.size(); ++a)
    for (size_t c = a + 1; c < st.bones.size(); ++c) {
      const Bone &p = st.bones[a], &q = st.bones[c];
      if (p.parent == q.parent || p.parent == q.child || q.parent == p.child) continue;
      if (p.drawn.norm() < 0.3 * p.length || q.drawn.norm() < 0.3 * q.length) continue;
      if (std::abs(p.drawn.norm() / p.length - q.drawn.norm() / q.length) > o.parallel_max_gap) continue;
      if (p.drawn.normalized().dot(q.drawn.normalized()) > cos_par) st.parallel.emplace_back(a, c);
    }
  add_mirror_pairs(s, st);
  if (static_cast<int>(in.radius.size()) == s.nodes()) {
    if (o.contact_weight > 0) add_contacts(in, st);
    if (o.smooth_weight > 0) add_spline_targets(in, o, st);
  }
  return st;
}

/// Drawing-frame positions (no offset) of every joint for `local`.
std::vector<Vec3> drawing_positions(const Pose3dInput& in, const std::vector<Eigen::Matrix4d>& world) {
  std::vector<Vec3> x;
  x.reserve(world.size());
  for (const auto& m : world) x.push_back(in.scale * (in.view * m.topRightCorner<3, 1>()));
  return x;
}

double order_value(const DepthOrder& o, const GestureSkeleton& s, const std::vector<Vec3>& x) {
  double v = 0.0;
  for (auto [n, c] : o.terms) v += c * x[s.node_joint[n]].z();
  return v;
}

/// The reflection about the symmetry plane of `m` at the positions `x`.
Eigen::Matrix3d mirror_of(const MirrorBones& m, const GestureSkeleton& s, const std::vector<Vec3>& x) {
  const Vec3 n = x[s.node_joint[m.plane_a]] - x[s.node_joint[m.plane_b]];
  if (n.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::Matrix3d::Identity() - 2.0 * n.normalized() * n.normalized().transpose();
}

/// Appends scale * coeff^T d(x_n - x_m)/d(omega) (m < 0: x_n alone) to `terms`.
void add_diff_terms(const GestureSkeleton& s, const Setup& st, const std::vector<Vec3>& x, int n,
                    int m, const Eigen::RowVector3d& coeff, double scale, solve::LinearTerms& terms) {
  auto one = [&](int node, double sign) {
    const Vec3& xn = x[s.node_joint[node]];
    for (int a : st.ancestors[node]) {
      const Eigen::RowVector3d row = coeff * minus_cross(xn - x[s.node_joint[a]]);
      for (int c = 0; c < 3; ++c)
        if (row(c) != 0.0) terms.emplace_back(st.var[a] + c, sign * scale * row(c));
    }
  };
  one(n, 1.0);
  if (m >= 0) one(m, -1.0);
}

/// The symmetry, contact and smoothness terms of one linearised step (5.7 Regularity).
void add_regularity(const Pose3dInput& in, const Setup& st, const Pose3dOptions& o,
                    const std::vector<Vec3>& x, solve::QpBuilder& qp) {
  const GestureSkeleton& s = *in.skeleton;
  const Eigen::Matrix3d id = Eigen::Matrix3d::Identity();
  for (const MirrorBones& m : st.symmetric) {
    const Bone &p = st.bones[m.a], &q = st.bones[m.b];
    const Eigen::Matrix3d r = mirror_of(m, s, x);
    const Vec3 va = x[s.node_joint[p.child]] - x[s.node_joint[p.parent]];
    const Vec3 vb = x[s.node_joint[q.child]] - x[s.node_joint[q.parent]];
    const Vec3 diff = va / p.length - r * vb / q.length;
    for (int k = 0; k < 3; ++k) {
      solve::LinearTerms terms;
      add_diff_terms(s, st, x, p.child, p.parent, id.row(k), 1.0 / p.length, terms);
      add_diff_terms(s, st, x, q.child, q.parent, r.row(k), -1.0 / q.length, terms);
      qp.add_squared(terms, -diff(k), o.symmetry_weight);
    }
  }
  const double w_l = 1.0 / (st.mean_length * st.mean_length);
  for (const Contact& c : st.contacts) {
    const double dz = x[s.node_joint[c.i]].z() - x[s.node_joint[c.j]].z();
    if (std::abs(dz) <= c.bound) continue;
    solve::LinearTerms terms;
    add_diff_terms(s, st, x, c.i, c.j, id.row(2), 1.0, terms);
    qp.add_squared(terms, std::copysign(c.bound, dz) - dz, o.contact_weight * w_l);
  }
  for (const SplineTarget& t : st.spline) {
    const Vec3 d = x[s.node_joint[t.node]] - x[s.node_joint[t.base]];
    for (int k = 0; k < 2; ++k) {
      solve::LinearTerms terms;
      add_diff_terms(s, st, x, t.node, t.base, id.row(k), 1.0, terms);
      qp.add_squared(terms, t.offset(k) - d(k), t.weight);
    }
  }
}

double merit(const Pose3dInput& in, const Setup& st, const Pose3dOptions& o,
             const std::vector<Vec3>& x, const std::vector<DepthOrder>& orders) {
  const GestureSkeleton& s = *in.skeleton;
  double e = 0.0;
  std::vector<Vec3> u(st.bones.size());
  for (size_t k = 0; k < st.bones.size(); ++k) {
    const Bone& b = st.bones[k];
    const Vec3 v = x[s.node_joint[b.child]] - x[s.node_joint[b.parent]];
    const double w = 1.0 / (b.length * b.length);
    e += w * ((v.head<2>() - b.drawn).squaredNorm() + b.w_v * v.z() * v.z());
    u[k] = v / b.length;
  }
  for (auto [a, c] : st.parallel) e += o.parallel_weight * (u[a] - u[c]).squaredNorm();
  for (const MirrorBones& m : st.symmetric)
    e += o.symmetry_weight * (u[m.a] - mirror_of(m, s, x) * u[m.b]).squaredNorm();
  const double w_l = 1.0 / (st.mean_length * st.mean_length);
  for (const Contact& c : st.contacts) {
    const double dz = x[s.node_joint[c.i]].z() - x[s.node_joint[c.j]].z();
    const double excess = std::max(0.0, std::abs(dz) - c.bound);
    e += o.contact_weight * w_l * excess * excess;
  }
  for (const SplineTarget& t : st.spline)
    e += t.weight * ((x[s.node_joint[t.node]] - x[s.node_joint[t.base]]).head<2>() - t.offset).squaredNorm();
  for (const DepthOrder& d : orders) {
    const double gap = std::max(0.0, d.margin - order_value(d, s, x)) / st.mean_length;
    e += o.order_penalty * gap * gap;
  }
  return e;
}

/// The linearised program of one iteration (variables: rotation increments per node).
solve::QuadraticProgram step_program(const Pose3dInput& in, const Setup& st, const Pose3dOptions& o,
                                     const std::vector<Vec3>& x,
                                     const std::vector<DepthOrder>& orders, double alpha) {
  const GestureSkeleton& s = *in.skeleton;
  solve::QpBuilder qp(st.variables);
  auto row_terms = [&](const std::vector<int>& anc, const Eigen::Matrix3d& d, int row,
                       double scale, solve::LinearTerms& terms) {
    for (int a : anc)
      for (int c = 0; c < 3; ++c)
        if (d(row, c) != 0.0) terms.emplace_back(st.var[a] + c, scale * d(row, c));
  };
  std::vector<Vec3> bone_vec(st.bones.size());
  for (size_t k = 0; k < st.bones.size(); ++k) {
    const Bone& b = st.bones[k];
    const Vec3 v = x[s.node_joint[b.child]] - x[s.node_joint[b.parent]];
    bone_vec[k] = v;
    const Eigen::Matrix3d d = minus_cross(v);
    const double w = 1.0 / (b.length * b.length);
    for (int r = 0; r < 3; ++r) {
      solve::LinearTerms terms;
      row_terms(st.ancestors[b.child], d, r, 1.0, terms);
      if (r < 2) qp.add_squared(terms, b.drawn(r) - v(r), w);
      else qp.add_squared(terms, -v.z(), w * b.w_v);
    }
  }
  for (auto [a, c] : st.parallel) {
    const Bone &p = st.bones[a], &q = st.bones[c];
    const Eigen::Matrix3d dp = minus_cross(bone_vec[a]), dq = minus_cross(bone_vec[c]);
    const Vec3 diff = bone_vec[a] / p.length - bone_vec[c] / q.length;
    for (int r = 0; r < 3; ++r) {
      solve::LinearTerms terms;
      row_terms(st.ancestors[p.child], dp, r, 1.0 / p.length, terms);
      row_terms(st.ancestors[q.child], dq, r, -1.0 / q.length, terms);
      qp.add_squared(terms, -diff(r), o.parallel_weight);
    }
  }
  add_regularity(in, st, o, x, qp);
  for (int v = 0; v < st.variables; ++v) qp.add_squared({{v, 1.0}}, 0.0, alpha);
  for (const DepthOrder& d : orders) {
    solve::LinearTerms terms;
    double value = 0.0;
    for (auto [n, coeff] : d.terms) {
      value += coeff * x[s.node_joint[n]].z();
      add_diff_terms(s, st, x, n, -1, Eigen::RowVector3d::UnitZ(), coeff, terms);
    }
    qp.add_inequality(terms, d.margin - value);
  }
  return qp.build();
}

/// local with every rotated node turned by its increment (drawing-frame axis-angle).
std::vector<rig::Transform> apply_step(const Pose3dInput& in, const Setup& st,
                                       const std::vector<rig::Transform>& local,
                                       const std::vector<Eigen::Matrix4d>& world,
                                       const Eigen::VectorXd& step) {
  const GestureSkeleton& s = *in.skeleton;
  std::vector<rig::Transform> out = local;
  for (int n = 0; n < s.nodes(); ++n) {
    if (st.var[n] < 0) continue;
    const Vec3 w = step.segment<3>(st.var[n]);
    const double angle = w.norm();
    if (angle < 1e-15) continue;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
    const Eigen::Matrix3d model_turn = in.view.transpose() * turn * in.view;
    const int j = s.node_joint[n];
    const int pj = in.rig->joints[j].parent;
    const Eigen::Matrix3d wp = rotation_of(pj < 0 ? in.rig->joints[j].parent_world : world[pj]);
    const Eigen::Quaterniond delta(Eigen::Matrix3d(wp.transpose() * model_turn * wp));
    out[j].rotation = (delta * out[j].rotation).normalized();
  }
  return out;
}

/// The kick of Pose3dOptions::kick_degrees, as one step (drawing-frame rotation vectors).
Eigen::VectorXd kick_step(const Pose3dInput& in, const Setup& st, const Pose3dOptions& o,
                          const std::vector<Vec3>& x) {
  const GestureSkeleton& s = *in.skeleton;
  Eigen::VectorXd step = Eigen::VectorXd::Zero(st.variables);
  const Vec3 front = in.view * in.forward;
  for (const Bone& b : st.bones) {
    if (s.node_children[b.parent].size() != 1 || b.drawn.norm() >= o.kick_below * b.length) continue;
    const Vec3 v = x[s.node_joint[b.child]] - x[s.node_joint[b.parent]];
    Vec3 axis = v.cross(front);
    if (axis.norm() < 1e-9 * v.norm() * std::max(front.norm(), 1e-12)) continue;
    step.segment<3>(st.var[b.parent]) = axis.normalized() * (o.kick_degrees * M_PI / 180.0);
  }
  return step;
}

}  // namespace

Pose3d solve_pose_3d(const Pose3dInput& in, const Pose3dOptions& o, const Deadline* deadline) {
  const GestureSkeleton& s = *in.skeleton;
  const rig::Rig& rig = *in.rig;
  if (static_cast<int>(in.embedding.size()) != s.nodes())
    throw InvalidInput("/embedding", "one 2D location per embedded joint is required");
  Setup st = make_setup(in, o);
  std::vector<DepthOrder> orders = in.orders;
  Pose3d out;
  out.orders = static_cast<int>(orders.size());
  std::vector<rig::Transform> local = in.start;
  if (local.empty())
    for (const rig::Joint& j : rig.joints) local.push_back(j.rest);
  auto world = rig::joint_world_transforms(rig, local);
  auto x = drawing_positions(in, world);
  if (o.kick_degrees > 0 && st.variables > 0) {
    local = apply_step(in, st, local, world, kick_step(in, st, o, x));
    world = rig::joint_world_transforms(rig, local);
    x = drawing_positions(in, world);
  }
  double energy = merit(in, st, o, x, orders);
  solve::SparseInteriorPointOptions step_solver;
  step_solver.tolerance = o.interior_tolerance;
  step_solver.dual_tolerance = o.interior_dual_tolerance;
  // One run of linearised steps from `x`, the stabilizer starting at o.stabilizer.
  auto iterate = [&]() {
    double alpha = o.stabilizer;
    for (int it = 0; it < o.max_iterations && st.variables > 0; ++it) {
      if (deadline) deadline->check("pose-from-gesture: 3D pose");
      ++out.iterations;
      // Without the orders the step is one direct KKT solve; the interior-point method
      // runs, started at that step, only when it violates a linearised order (the same
      // minimiser when no order is active).
      solve::QpSolution sol;
      try {
        const solve::QuadraticProgram qp = step_program(in, st, o, x, orders, alpha);
        solve::QuadraticProgram free = qp;
        free.inequality.resize(0, st.variables);
        free.inequality_lower.resize(0);
        free.inequality_upper.resize(0);
        sol = solve::solve_qp(free, {}, deadline);
        if (qp.inequality.rows() > 0 && qp.max_violation(sol.x) > 1e-9) {
          if (o.interior_point == Pose3dOptions::InteriorPoint::kSparse)
            sol = solve::solve_qp_sparse_interior_point(qp, step_solver, deadline, &sol.x);
          else
            sol = solve::solve_qp(qp, {}, deadline, &sol.x);
        }
      } catch (const Unsolvable&) {
        if (orders.empty()) throw;
        orders.clear();  // contradicting orders: solve by the other cues alone
        out.orders_dropped = true;
        energy = merit(in, st, o, x, orders);
        continue;
      }
      const auto next_local = apply_step(in, st, local, world, sol.x);
      const auto next_world = rig::joint_world_transforms(rig, next_local);
      const auto next_x = drawing_positions(in, next_world);
      const double next_energy = merit(in, st, o, next_x, orders);
      if (next_energy <= energy) {
        local = next_local;
        world = next_world;
        x = next_x;
        energy = next_energy;
        alpha = std::max(alpha * o.stabilizer_decay, o.min_stabilizer);
        if (sol.x.cwiseAbs().maxCoeff() < o.step_tolerance) break;
      } else {
        alpha *= 4.0;
        if (alpha > 1e9) break;
      }
    }
  };
  iterate();
  // The energy that ranks the candidates is the first solve's: symmetry is a post-process.
  out.energy = merit(in, st, o, x, {});
  // Symmetry (5.7): detected in 3D, so enforced by a second run from the first pose.
  if (o.symmetry_weight > 0) {
    const double cos_sym = std::cos(o.symmetry_degrees * M_PI / 180.0);
    for (const MirrorBones& m : st.mirror) {
      const Bone &p = st.bones[m.a], &q = st.bones[m.b];
      const Vec3 va = x[s.node_joint[p.child]] - x[s.node_joint[p.parent]];
      const Vec3 vb = mirror_of(m, s, x) * (x[s.node_joint[q.child]] - x[s.node_joint[q.parent]]);
      if (va.normalized().dot(vb.normalized()) > cos_sym) st.symmetric.push_back(m);
    }
    out.symmetric = static_cast<int>(st.symmetric.size());
    if (!st.symmetric.empty()) {
      energy = merit(in, st, o, x, orders);
      iterate();
    }
  }
  // Placement: embedded joints centred on the embedding, the nearest joint at depth 0.
  Vec2 shift = Vec2::Zero();
  for (int n = 0; n < s.nodes(); ++n) shift += in.embedding[n] - x[s.node_joint[n]].head<2>();
  shift /= static_cast<double>(s.nodes());
  double z_min = std::numeric_limits<double>::infinity();
  for (const Vec3& p : x) z_min = std::min(z_min, p.z());
  out.view.rotation = in.view;
  out.view.scale = in.scale;
  out.view.offset = Vec3(shift.x(), shift.y(), -z_min);
  out.local = std::move(local);
  out.positions.reserve(x.size());
  for (const Vec3& p : x) out.positions.push_back(p + out.view.offset);
  out.contacts = static_cast<int>(st.contacts.size());
  out.smoothed = static_cast<int>(st.spline.size());
  for (const DepthOrder& d : orders)
    if (order_value(d, s, x) < d.margin - 0.01 * st.mean_length) ++out.orders_violated;
  return out;
}

}  // namespace sketchlift::gesture
