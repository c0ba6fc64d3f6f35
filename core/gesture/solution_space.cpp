// core/gesture/solution_space.cpp
#include "core/gesture/solution_space.h"

#include <algorithm>
#include <cmath>

#include "core/deadline.h"
#include "core/sketch/curvature_extrema.h"

namespace sketchlift::gesture {
namespace {

std::vector<double> radii_to_try(const JointRadius& r, double epsilon, int max_radii) {
  std::vector<double> out{r.radius};
  for (double x = r.min; x <= r.max + 1e-12 && static_cast<int>(out.size()) < max_radii; x += epsilon)
    if (std::abs(x - r.radius) > 0.5 * epsilon) out.push_back(x);
  return out;
}

/// Per sample: arc distance to the nearest curvature extremum of its stroke (inf when none).
std::vector<double> extremum_distance(const ContourSamples& cs, const Drawing* drawing) {
  std::vector<double> out(cs.samples.size(), std::numeric_limits<double>::infinity());
  if (!drawing) return out;
  for (size_t s = 0; s < cs.stroke_samples.size(); ++s) {
    const auto ext = sketch::curvature_extrema(drawing->strokes[s], drawing->closed[s]);
    for (int i : cs.stroke_samples[s])
      for (const auto& e : ext) out[i] = std::min(out[i], std::abs(cs.samples[i].s - e.s));
  }
  return out;
}

std::vector<Candidate> grid_candidates(const ContourSamples& cs, double radius, int max_count) {
  if (max_count <= 0) return {};
  double step = cs.epsilon;
  const double w = std::max(cs.bbox.width, cs.epsilon), h = std::max(cs.bbox.height, cs.epsilon);
  while ((std::floor(w / step) + 1) * (std::floor(h / step) + 1) > max_count) step *= 1.25;
  const int nx = static_cast<int>(std::floor(w / step)) + 1;
  const int ny = static_cast<int>(std::floor(h / step)) + 1;
  const double ox = cs.bbox.x + 0.5 * (w - (nx - 1) * step);
  const double oy = cs.bbox.y + 0.5 * (h - (ny - 1) * step);
  std::vector<Candidate> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Candidate c;
      c.position = Vec2(ox + i * step, oy + j * step);
      c.radius = radius;
      out.push_back(std::move(c));
    }
  return out;
}

}  // namespace

int escaping_rays(const CostContext& costs, const Vec2& p, int rays) {
  const ContourSamples& cs = *costs.samples;
  const double reach = cs.diagonal + 2 * cs.epsilon;
  int out = 0;
  for (int k = 0; k < rays; ++k) {
    const double t = 2.0 * M_PI * (k + 0.5) / rays;
    if (!costs.strokes->ray_crosses(p, Vec2(std::cos(t), std::sin(t)), reach)) ++out;
  }
  return out;
}

std::vector<NodeCandidates> solution_space(const CostContext& costs,
                                           const GestureSkeleton& skeleton,
                                           const std::vector<JointRadius>& radii_px,
                                           const SolutionSpaceOptions& options,
                                           const Deadline* deadline) {
  const ContourSamples& cs = *costs.samples;
  const std::vector<double> extremum = extremum_distance(cs, costs.drawing);
  std::vector<NodeCandidates> out(skeleton.nodes());
  for (int node = 0; node < skeleton.nodes(); ++node) {
    if (deadline) deadline->check("pose-from-gesture: solution space");
    const bool terminal = skeleton.terminal(node);
    std::vector<Candidate> tangent;
    for (double r : radii_to_try(radii_px[node], cs.epsilon, options.max_radii)) {
      for (size_t i = 0; i < cs.samples.size(); ++i)
        for (int side : {1, -1}) {
          Candidate c;
          c.position = cs.samples[i].point + side * r * cs.samples[i].normal;
          c.radius = r;
          c.sample = static_cast<int>(i);
          c.side = side;
          c.contour = cs.samples[i].contour;
          c.chain = cs.samples[i].chain;
          c.unary = circle_alignment(costs, c.position, r, terminal, &c.aligned);
          set_matched_chains(cs, c);
          if (c.unary < 1.0) tangent.push_back(std::move(c));
        }
    }
    // Best first; ties go to the sample nearer a curvature extremum, then to the lower index.
    std::sort(tangent.begin(), tangent.end(), [&](const Candidate& a, const Candidate& b) {
      if (a.unary != b.unary) return a.unary < b.unary;
      if (extremum[a.sample] != extremum[b.sample]) return extremum[a.sample] < extremum[b.sample];
      if (a.sample != b.sample) return a.sample < b.sample;
      if (a.side != b.side) return a.side > b.side;
      return a.radius < b.radius;
    });
    // Consolidation: one location per neighbourhood of a contour side.
    const double keep_apart = options.consolidate_fraction * cs.epsilon;
    NodeCandidates& nc = out[node];
    for (Candidate& c : tangent) {
      if (static_cast<int>(nc.list.size()) >= options.max_contour_candidates) break;
      bool near = false;
      for (const Candidate& k : nc.list)
        if (k.side == c.side && k.contour == c.contour &&
            (k.position - c.position).norm() < keep_apart) {
          near = true;
          break;
        }
      if (near) continue;
      if (options.max_escaping_rays >= 0 &&
          escaping_rays(costs, c.position, options.enclosure_rays) > options.max_escaping_rays)
        continue;
      nc.list.push_back(std::move(c));
    }
    nc.grid_begin = static_cast<int>(nc.list.size());
    for (Candidate& g : grid_candidates(cs, radii_px[node].radius, options.max_grid_candidates))
      nc.list.push_back(std::move(g));
  }
  return out;
}

}  // namespace sketchlift::gesture
