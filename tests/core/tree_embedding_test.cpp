// tests/core/tree_embedding_test.cpp — the terminal search of thesis 5.5.5 on a hand-built
// embedding problem whose E_match minimum misses the coverage.
#include "core/gesture/tree_embedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/gesture/contour_samples.h"

namespace sketchlift::gesture {
namespace {

/// A root with two terminal children (bones of length 200) over one straight stroke
/// (0,0)-(400,0). The root sits at (200,10). Each terminal has seven placements on the
/// right half of the circle of radius 200 round the root, every bone at its length, the
/// cheapest (unary 0.1) on the stroke's line at (400,10) and the others dearer the further
/// they turn (up to 0.26); terminal 2 also has its drawn placement (0,10), last by unary (0.9).
struct TwoArms {
  TwoArms() {
    drawing.strokes.push_back({Vec2(0, 0), Vec2(400, 0)});
    drawing.closed.push_back(false);
    samples = contour_samples(drawing);
    grid = std::make_unique<geometry::PointGrid2>(samples.points, samples.epsilon);
    strokes = std::make_unique<geometry::SegmentIndex2>(drawing.strokes, drawing.closed);
    skeleton.root = 0;
    skeleton.node_joint = {0, 1, 2};
    skeleton.node_parent = {-1, 0, 0};
    skeleton.node_children = {{1, 2}, {}, {}};
    skeleton.node_length = {0.0, 200.0, 200.0};
    skeleton.bind = {Vec3(0, 0, 0), Vec3(200, 0, 0), Vec3(-200, 0, 0)};
    const Vec2 root(200, 10);
    auto at = [](const Vec2& p, double unary) {
      Candidate c;
      c.position = p;
      c.radius = 10.0;
      c.unary = unary;
      return c;
    };
    candidates.resize(3);
    candidates[0].list = {at(root, 0.0)};
    for (int n : {1, 2})
      for (int k = 0; k < 7; ++k) {
        const double t = (-30.0 + 10.0 * k) * M_PI / 180.0;
        const double unary = 0.1 + 0.05 * std::abs(k - 3) + (k > 3 ? 0.01 : 0.0);
        candidates[n].list.push_back(at(root + 200.0 * Vec2(std::cos(t), std::sin(t)), unary));
      }
    candidates[2].list.push_back(at(Vec2(0, 10), 0.9));
    for (auto& nc : candidates) nc.grid_begin = static_cast<int>(nc.list.size());
    input.skeleton = &skeleton;
    input.candidates = &candidates;
    input.costs.drawing = &drawing;
    input.costs.samples = &samples;
    input.costs.sample_grid = grid.get();
    input.costs.strokes = strokes.get();
    input.scale = 1.0;
  }
  Drawing drawing;
  ContourSamples samples;
  std::unique_ptr<geometry::PointGrid2> grid;
  std::unique_ptr<geometry::SegmentIndex2> strokes;
  GestureSkeleton skeleton;
  std::vector<NodeCandidates> candidates;
  EmbeddingInput input;
};

TEST(EmbedSkeleton, FindsATerminalPlacementRankedLastByUnaryWhenOnlyItMeetsTheCoverage) {
  TwoArms f;
  // The E_match minimum puts both terminals on the right: half the stroke is covered.
  const MrfSolution free = solve_tree_mrf(matching_mrf(f.input));
  EXPECT_EQ(free.labels[1], 3);
  EXPECT_EQ(free.labels[2], 3);
  Embedding collapsed;
  for (int n = 0; n < 3; ++n) collapsed.joints.push_back(f.candidates[n].list[free.labels[n]]);
  evaluate_global(f.input, {}, collapsed);
  EXPECT_LT(collapsed.coverage, 0.6);

  const Embedding e = embed_skeleton(f.input);
  EXPECT_EQ(e.joints[2].position, Vec2(0, 10));  // 8th by unary cost
  EXPECT_EQ(e.joints[1].position, Vec2(400, 10));
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_EQ(e.overlaps, 0);
  // E_match: unary 0.1 + 0.9, two bones at their length off any shared contour (1 each).
  EXPECT_NEAR(e.energy, 0.1 + 0.9 + 2.0, 1e-9);
  EXPECT_NEAR(e.energy, matching_energy(f.input, e.joints), 1e-9);
  EXPECT_GT(e.energy, free.energy);
}

TEST(EmbedSkeleton, KeepsTheEnergyMinimumWhenNoPlacementCoversMore) {
  TwoArms f;
  // Without the drawn placement the search has nothing better than the E_match minimum.
  f.candidates[2].list.pop_back();
  f.candidates[2].grid_begin = static_cast<int>(f.candidates[2].list.size());
  const MrfSolution free = solve_tree_mrf(matching_mrf(f.input));
  const Embedding e = embed_skeleton(f.input);
  EXPECT_NEAR(e.energy, free.energy, 1e-9);
  EXPECT_NEAR(e.energy, 0.1 + 0.1 + 2.0, 1e-9);
}

TEST(EmbedSkeleton, AsksForNinetyPercentCoverage) {
  TwoArms f;
  // Terminal 2: on the right (both arms on one side), drawn 60 short at (60,10), which
  // leaves the stroke's six samples x = 0..40 uncovered (45 of 51), or at its drawn place.
  f.candidates[2].list = {f.candidates[2].list[3], f.candidates[2].list[3],
                          f.candidates[2].list.back()};
  f.candidates[2].list[1].position = Vec2(60, 10);
  f.candidates[2].grid_begin = 3;
  f.input.costs.options.foreshortening_sigma = 4.0;  // C_l of the short arm: 60^2 / 2 64^2
  Embedding short_arm;
  short_arm.joints = {f.candidates[0].list[0], f.candidates[1].list[3], f.candidates[2].list[1]};
  evaluate_global(f.input, {}, short_arm);
  EXPECT_NEAR(short_arm.coverage, 45.0 / 51.0, 1e-9);
  // The short arm is cheaper (0.1 + 0.44 against 0.9) and meets the thesis' 85%, not 90%.
  const Embedding e = embed_skeleton(f.input);
  EXPECT_EQ(e.joints[2].position, Vec2(0, 10));
  EXPECT_NEAR(e.energy, 0.1 + 0.9 + 2.0, 1e-9);
  EmbeddingOptions thesis;
  thesis.min_coverage = 0.85;
  const Embedding loose = embed_skeleton(f.input, thesis);
  EXPECT_EQ(loose.joints[2].position, Vec2(60, 10));
  EXPECT_NEAR(loose.energy, 0.1 + 0.1 + 3600.0 / (2 * 64.0 * 64.0) + 2.0, 1e-9);
}

}  // namespace
}  // namespace sketchlift::gesture
