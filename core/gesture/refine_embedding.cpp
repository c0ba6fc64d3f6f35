// core/gesture/refine_embedding.cpp
#include "core/gesture/refine_embedding.h"

#include <cmath>
#include <random>

#include "core/deadline.h"

namespace sketchlift::gesture {

Embedding refine_embedding(const EmbeddingInput& input, const Embedding& start,
                           const EmbeddingOptions& embedding_options, const RefineOptions& options,
                           const Deadline* deadline) {
  const GestureSkeleton& s = *input.skeleton;
  Embedding e = start;
  e.energy = matching_energy(input, e.joints);
  std::mt19937 rng(options.seed);
  const double sigma = options.step_fraction * input.costs.samples->epsilon;
  for (int round = 0; round < options.rounds; ++round)
    for (int i = 0; i < s.nodes(); ++i) {
      if (deadline) deadline->check("pose-from-gesture: 2D refinement");
      for (int t = 0; t < options.tries; ++t) {
        // Two uniform draws through Box-Muller: identical on every standard library.
        const double u1 = (rng() + 1.0) / 4294967297.0, u2 = rng() / 4294967296.0;
        const double r = sigma * std::sqrt(-2.0 * std::log(u1));
        const Vec2 step(r * std::cos(2 * M_PI * u2), r * std::sin(2 * M_PI * u2));
        if (step.norm() < 1e-12) continue;
        Candidate moved = e.joints[i];
        moved.position += step;
        if (!input.costs.strokes->ray_hits(e.joints[i].position, step.normalized(), step.norm())
                 .empty())
          continue;
        if (moved.sample >= 0)
          moved.unary = circle_alignment(input.costs, moved.position, moved.radius, s.terminal(i),
                                         &moved.aligned);
        set_matched_chains(*input.costs.samples, moved);
        std::vector<Candidate> joints = e.joints;
        joints[i] = std::move(moved);
        const double energy = matching_energy(input, joints);
        if (energy < e.energy) {
          e.joints = std::move(joints);
          e.energy = energy;
        }
      }
    }
  evaluate_global(input, embedding_options, e);
  return e;
}

}  // namespace sketchlift::gesture
