// tests/core/embedding_costs_test.cpp — the unary and bone costs of thesis 5.5.2–5.5.3.
#include "core/gesture/embedding_costs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/gesture/contour_samples.h"

namespace sketchlift::gesture {
namespace {

Drawing circle_and_line(const Vec2& centre, double r) {
  Drawing d;
  Polyline2 circle;
  for (int k = 0; k < 120; ++k) {
    const double t = 2 * M_PI * k / 120;
    circle.push_back(centre + r * Vec2(std::cos(t), std::sin(t)));
  }
  d.strokes.push_back(circle);
  d.closed.push_back(true);
  // A long stroke far away, so the drawing (and epsilon) is not the circle's alone.
  d.strokes.push_back({Vec2(0, 400), Vec2(400, 400)});
  d.closed.push_back(false);
  return d;
}

struct Fixture {
  explicit Fixture(const Drawing& drawing)
      : d(drawing), samples(contour_samples(d)), grid(samples.points, samples.epsilon),
        strokes(d.strokes, d.closed) {
    c.drawing = &d;
    c.samples = &samples;
    c.sample_grid = &grid;
    c.strokes = &strokes;
  }
  Drawing d;
  ContourSamples samples;
  geometry::PointGrid2 grid;
  geometry::SegmentIndex2 strokes;
  CostContext c;
};

/// A joint of radius 50 tangent to stroke 0 (y = 0) or 1 (y = 100) of two horizontal strokes,
/// on their inner side, at the sample nearest x.
Candidate between_strokes(const Fixture& f, int stroke, double x) {
  const ContourSamples& s = f.samples;
  int best = s.stroke_samples[stroke][0];
  for (int k : s.stroke_samples[stroke])
    if (std::abs(s.samples[k].point.x() - x) < std::abs(s.samples[best].point.x() - x)) best = k;
  Candidate c;
  c.sample = best;
  c.side = s.samples[best].normal.y() * (stroke == 0 ? 1 : -1) > 0 ? 1 : -1;
  c.contour = s.samples[best].contour;
  c.chain = s.samples[best].chain;
  c.radius = 50;
  c.position = s.samples[best].point + c.side * 50.0 * s.samples[best].normal;
  c.unary = circle_alignment(f.c, c.position, c.radius, false, &c.aligned);
  return c;
}

TEST(CircleAlignment, ADrawnCircleOfRadiusRAttractsAJointOfRadiusR) {
  const Vec2 centre(150, 120);
  const double r = 40;
  Fixture f(circle_and_line(centre, r));
  EXPECT_LT(circle_alignment(f.c, centre, r, true), 0.1);
  // The same place is a poor fit for a joint of another radius ...
  EXPECT_GT(circle_alignment(f.c, centre, 0.6 * r, true), 0.85);
  EXPECT_GT(circle_alignment(f.c, centre, 1.5 * r, false), 0.85);
  // ... and the best place for radius r, over a grid around the circle, is its centre.
  Vec2 best = Vec2::Zero();
  double best_cost = 2.0;
  for (double x = centre.x() - r; x <= centre.x() + r; x += 2.0)
    for (double y = centre.y() - r; y <= centre.y() + r; y += 2.0) {
      const double cost = circle_alignment(f.c, Vec2(x, y), r, false);
      if (cost < best_cost) { best_cost = cost; best = Vec2(x, y); }
    }
  EXPECT_LT((best - centre).norm(), f.samples.epsilon);
}

TEST(CircleAlignment, ATerminalMatchedBelowFifteenPercentCostsTheMaximum) {
  // A short arc: 5% of a circle.
  Drawing d;
  Polyline2 arc;
  for (int k = 0; k <= 12; ++k) {
    const double t = 0.1 * M_PI * k / 12;
    arc.push_back(Vec2(100, 100) + 40 * Vec2(std::cos(t), std::sin(t)));
  }
  d.strokes.push_back(arc);
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(0, 300), Vec2(300, 300)});
  d.closed.push_back(false);
  Fixture f(d);
  EXPECT_EQ(circle_alignment(f.c, Vec2(100, 100), 40, true), 1.0);
  EXPECT_LT(circle_alignment(f.c, Vec2(100, 100), 40, false), 0.95);
}

TEST(BoneCost, OrientationConstraintRejectsAFlippedBone) {
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(200, 0)});
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(0, 100), Vec2(200, 100)});
  d.closed.push_back(false);
  Fixture f(d);
  // Two samples on the first stroke, 100 apart.
  const auto& on_first = f.samples.stroke_samples[0];
  const int i = on_first[on_first.size() / 4], j = on_first[3 * on_first.size() / 4];
  auto at = [&](int sample, int side) {
    Candidate c;
    c.sample = sample;
    c.side = side;
    c.contour = f.samples.samples[sample].contour;
    c.radius = 10;
    c.position = f.samples.samples[sample].point + side * 10.0 * f.samples.samples[sample].normal;
    return c;
  };
  const double length = (f.samples.samples[i].point - f.samples.samples[j].point).norm();
  const double same_side = bone_cost(f.c, at(i, 1), at(j, 1), length);
  EXPECT_TRUE(std::isfinite(same_side));
  EXPECT_LT(same_side, 0.05);  // straight contour, exact length, no crossing
  EXPECT_TRUE(std::isinf(bone_cost(f.c, at(i, 1), at(j, -1), length)));
  EXPECT_TRUE(std::isinf(bone_cost(f.c, at(i, -1), at(j, 1), length)));
  // From the matched samples: the stretch between them is 100 long, it orients the bone.
  CostContext matched = f.c;
  matched.options.matched_contours = true;
  EXPECT_LT(bone_cost(matched, at(i, 1), at(j, 1), length), 0.05);
  EXPECT_TRUE(std::isinf(bone_cost(matched, at(i, 1), at(j, -1), length)));
  EXPECT_TRUE(std::isinf(bone_cost(matched, at(i, -1), at(j, 1), length)));
  // A bone crossing a stroke pays the consistency penalty.
  Candidate far = at(j, 1);
  far.position.y() = 150;  // beyond the second stroke
  far.contour = -1;
  far.sample = -1;
  EXPECT_GT(bone_cost(f.c, at(i, 1), far, (far.position - at(i, 1).position).norm()), 0.85);
}

TEST(BoneCost, MatchedSamplesJoinTheTwoOutlinesOfOneLimb) {
  // A limb drawn as two parallel outlines 100 apart; the elbow's circle (radius 50) is
  // tangent to the upper outline, the wrist's to the lower one, 150 apart along the limb.
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(300, 0)});
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(0, 100), Vec2(300, 100)});
  d.closed.push_back(false);
  Fixture f(d);
  f.c.options.matched_contours = true;
  const ContourSamples& s = f.samples;
  auto inside = [&](int stroke, double x) { return between_strokes(f, stroke, x); };
  const Candidate elbow = inside(0, 75), wrist = inside(1, 225);
  ASSERT_NEAR(elbow.position.y(), 50.0, 1e-6);
  ASSERT_NEAR(wrist.position.y(), 50.0, 1e-6);
  EXPECT_NE(elbow.chain, wrist.chain);  // the originating samples share no contour
  const double length = (elbow.position - wrist.position).norm();
  // Both circles match samples on both outlines: one contour, straight (arc = chord).
  const BoneContour bc = bone_contour(s, elbow, wrist);
  EXPECT_TRUE(bc.chained);
  EXPECT_NEAR(bc.excess, 0.0, 1e-9);
  const BoneTerms matched = bone_terms(f.c, elbow, wrist, length);
  EXPECT_EQ(matched.consistency, 0.0);
  EXPECT_NEAR(matched.conformity, 0.0, 1e-9);
  EXPECT_NEAR(matched.total, 0.0, 1e-9);
  // From the originating samples alone the bone shares no contour: C_c = C_cf = 1, E = 1.
  CostContext originating = f.c;
  originating.options.matched_contours = false;
  originating.options.matched_chains = false;
  const BoneTerms alone = bone_terms(originating, elbow, wrist, length);
  EXPECT_EQ(alone.consistency, 1.0);
  EXPECT_NEAR(alone.total, 1.0, 1e-12);
  // A wrist placed outside the limb, beyond the lower outline: the elbow and it lie on
  // opposite sides of the stretch of that outline between their matched samples.
  Candidate outside = wrist;
  outside.position.y() = 150;
  outside.side = -1;
  outside.unary = circle_alignment(f.c, outside.position, outside.radius, false, &outside.aligned);
  const BoneContour across = bone_contour(s, elbow, outside);
  ASSERT_EQ(across.segments.size(), 1u);
  EXPECT_GE(across.segments[0].arc, 2 * s.epsilon);
  EXPECT_TRUE(orientation_violated(f.c, elbow, outside, across));
  EXPECT_TRUE(std::isinf(bone_cost(f.c, elbow, outside, (outside.position - elbow.position).norm())));
}

TEST(BoneCost, MatchedChainsMakeTheTwoOutlinesOfOneLimbOneContour) {
  // The limb of the test above: two parallel outlines 100 apart, the elbow's circle
  // (radius 50) tangent to the upper one, the wrist's to the lower one. With
  // matched_chains the originating samples keep deciding orientation and conformity, but
  // C_c asks whether the matched samples share a chain: both circles touch both outlines.
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(300, 0)});
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(0, 100), Vec2(300, 100)});
  d.closed.push_back(false);
  Fixture f(d);
  const ContourSamples& s = f.samples;
  auto tangent = [&](int stroke, double x) {
    Candidate c = between_strokes(f, stroke, x);
    set_matched_chains(s, c);
    return c;
  };
  const Candidate elbow = tangent(0, 75), wrist = tangent(1, 225);
  ASSERT_NE(elbow.chain, wrist.chain);
  EXPECT_EQ(elbow.chains, (std::vector<int>{s.stroke_chain[0], s.stroke_chain[1]}));
  EXPECT_EQ(wrist.chains, elbow.chains);
  const double length = (elbow.position - wrist.position).norm();
  f.c.options.matched_chains = false;  // the originating samples alone: no shared contour
  EXPECT_NEAR(bone_terms(f.c, elbow, wrist, length).total, 1.0, 1e-12);
  f.c.options.matched_chains = true;  // the default
  const BoneTerms t = bone_terms(f.c, elbow, wrist, length);
  EXPECT_EQ(t.consistency, 0.0);
  EXPECT_EQ(t.conformity, 0.0);  // across two strokes: straight, as across a touch
  EXPECT_NEAR(t.total, 0.0, 1e-12);
  // A wrist on a third stroke far below matches neither outline: still C_c = 1.
  d.strokes.push_back({Vec2(0, 400), Vec2(300, 400)});
  d.closed.push_back(false);
  Fixture g(d);
  Candidate far;
  far.sample = g.samples.stroke_samples[2][5];
  far.side = 1;
  far.contour = g.samples.samples[far.sample].contour;
  far.chain = g.samples.samples[far.sample].chain;
  far.radius = 50;
  far.position = g.samples.samples[far.sample].point - 50.0 * Vec2::UnitY();
  far.unary = circle_alignment(g.c, far.position, far.radius, false, &far.aligned);
  set_matched_chains(g.samples, far);
  Candidate e2 = elbow;
  set_matched_chains(g.samples, e2);
  EXPECT_EQ(bone_terms(g.c, e2, far, (far.position - e2.position).norm()).consistency, 1.0);
}

TEST(BoneCost, MatchedOrientationAcceptsABoneUnderAnOccludingOutline) {
  // A head outline (circle of radius 30) and a neck joint below it whose circle touches the
  // chin from outside: the neck-head bone passes under the chin. Both originate at the
  // chin sample, on opposite sides.
  Drawing d;
  Polyline2 head;
  for (int k = 0; k < 120; ++k) {
    const double t = 2 * M_PI * k / 120;
    head.push_back(Vec2(150, 100) + 30 * Vec2(std::cos(t), std::sin(t)));
  }
  d.strokes.push_back(head);
  d.closed.push_back(true);
  d.strokes.push_back({Vec2(0, 300), Vec2(300, 300)});
  d.closed.push_back(false);
  Fixture f(d);
  const ContourSamples& s = f.samples;
  int chin = s.stroke_samples[0][0];
  for (int k : s.stroke_samples[0])
    if ((s.samples[k].point - Vec2(150, 130)).norm() < (s.samples[chin].point - Vec2(150, 130)).norm())
      chin = k;
  auto at = [&](const Vec2& centre, double r) {
    Candidate c;
    c.sample = chin;
    c.side = (centre - s.samples[chin].point).dot(s.samples[chin].normal) >= 0 ? 1 : -1;
    c.contour = s.samples[chin].contour;
    c.chain = s.samples[chin].chain;
    c.radius = r;
    c.position = s.samples[chin].point + c.side * r * s.samples[chin].normal;
    c.unary = circle_alignment(f.c, c.position, r, false, &c.aligned);
    return c;
  };
  const Candidate neck = at(Vec2(150, 170), 40), skull = at(Vec2(150, 100), 30);
  ASSERT_NE(neck.side, skull.side);
  const double length = (neck.position - skull.position).norm();
  // From the originating samples: opposite sides of one contour, prohibited.
  EXPECT_TRUE(std::isinf(bone_cost(f.c, neck, skull, length)));
  // From the matched samples: the shared stretch of the chin is shorter than 2 epsilon,
  // so it does not orient the bone; the bone crosses its own contour and pays C_c = 1.
  f.c.options.matched_contours = true;
  const BoneContour bc = bone_contour(s, neck, skull);
  ASSERT_FALSE(bc.segments.empty());
  EXPECT_LT(bc.segments.front().arc, 2 * s.epsilon);
  EXPECT_FALSE(orientation_violated(f.c, neck, skull, bc));
  EXPECT_TRUE(crosses_own_contour(f.c, neck, skull, bc));
  const BoneTerms t = bone_terms(f.c, neck, skull, length);
  EXPECT_TRUE(std::isfinite(t.total));
  EXPECT_EQ(t.consistency, 1.0);
  EXPECT_NEAR(t.total, 1.0 - (1.0 - t.conformity) * 0.1, 1e-9);
}

/// The candidate 10 px along the normal of `sample`, on its side 1.
Candidate beside_sample(const Fixture& f, int sample) {
  Candidate c;
  c.sample = sample;
  c.side = 1;
  c.contour = f.samples.samples[sample].contour;
  c.chain = f.samples.samples[sample].chain;
  c.position = f.samples.samples[sample].point + 10.0 * f.samples.samples[sample].normal;
  return c;
}

TEST(BoneCost, StretchingCostsMoreThanForeshortening) {
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(200, 0)});
  d.closed.push_back(false);
  Fixture f(d);
  const auto& on = f.samples.stroke_samples[0];
  const auto at = [&](int sample) { return beside_sample(f, sample); };
  const Candidate a = at(on[on.size() / 4]), b = at(on[3 * on.size() / 4]);
  const double drawn = (a.position - b.position).norm();
  const double sigma = f.c.sigma();
  const double stretched = bone_cost(f.c, a, b, drawn - 0.5 * sigma);  // drawn longer than the bone
  const double shortened = bone_cost(f.c, a, b, drawn + 0.5 * sigma);  // drawn foreshortened
  EXPECT_GT(stretched, shortened);
  EXPECT_GT(shortened, 0.01);
}

TEST(BoneCost, StretchSaturatesAtOneWhileForeshorteningKeepsGrowing) {
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(200, 0)});
  d.closed.push_back(false);
  Fixture f(d);
  const auto& on = f.samples.stroke_samples[0];
  const auto at = [&](int sample) { return beside_sample(f, sample); };
  const Candidate a = at(on[on.size() / 4]), b = at(on[3 * on.size() / 4]);
  const double drawn = (a.position - b.position).norm();
  const double sigma = f.c.sigma();
  // Drawn 2 sigma longer than the bone: (2 sigma)^2 / 2 (sigma / 3)^2 = 18, capped at 1.
  EXPECT_NEAR(bone_terms(f.c, a, b, drawn - 2 * sigma).length, 1.0, 1e-12);
  // Drawn 2 sigma shorter: (2 sigma)^2 / 2 (2 sigma)^2 = 0.5; 6 sigma shorter: 4.5.
  EXPECT_NEAR(bone_terms(f.c, a, b, drawn + 2 * sigma).length, 0.5, 1e-9);
  EXPECT_NEAR(bone_terms(f.c, a, b, drawn + 6 * sigma).length, 4.5, 1e-9);
  // On one straight stroke: conformity and consistency are 0, E(i, j) is C_l alone.
  const BoneTerms t = bone_terms(f.c, a, b, drawn + 6 * sigma);
  EXPECT_NEAR(t.conformity, 0.0, 1e-12);
  EXPECT_EQ(t.consistency, 0.0);
  EXPECT_NEAR(t.total, 4.5, 1e-9);
}

TEST(BoneCost, StrokesTouchingEndToEndAreOneChainForConsistency) {
  // An L drawn as two strokes meeting at (200, 0), and a third stroke apart.
  Drawing d;
  d.strokes.push_back({Vec2(0, 0), Vec2(200, 0)});
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(200, 0), Vec2(200, 200)});
  d.closed.push_back(false);
  d.strokes.push_back({Vec2(0, 100), Vec2(100, 200)});
  d.closed.push_back(false);
  Fixture f(d);
  const auto& s = f.samples;
  EXPECT_NE(s.stroke_contour[0], s.stroke_contour[1]);  // a corner is no Gestalt bridge
  EXPECT_EQ(s.stroke_chain[0], s.stroke_chain[1]);
  EXPECT_NE(s.stroke_chain[0], s.stroke_chain[2]);
  auto at = [&](int sample) {
    Candidate c;
    c.sample = sample;
    c.side = -1;  // inside the L
    c.contour = s.samples[sample].contour;
    c.chain = s.samples[sample].chain;
    c.radius = 10;
    c.position = s.samples[sample].point - 10.0 * s.samples[sample].normal;
    return c;
  };
  const Candidate a = at(s.stroke_samples[0][2]);
  const Candidate b = at(s.stroke_samples[1][s.stroke_samples[1].size() / 2]);
  const Candidate c = at(s.stroke_samples[2][s.stroke_samples[2].size() / 2]);
  const double ab = (a.position - b.position).norm(), ac = (a.position - c.position).norm();
  // Across the touch: consistent, taken as straight (like a bridge): E(i, j) = C_l = 0.
  const BoneTerms across = bone_terms(f.c, a, b, ab);
  EXPECT_EQ(across.consistency, 0.0);
  EXPECT_EQ(across.conformity, 0.0);
  EXPECT_NEAR(across.total, 0.0, 1e-12);
  // To the stroke apart: C_c = 1, C_cf = 1, E = 1.
  const BoneTerms apart = bone_terms(f.c, a, c, ac);
  EXPECT_EQ(apart.consistency, 1.0);
  EXPECT_NEAR(apart.total, 1.0, 1e-12);
}

TEST(AngleCost, ZeroAtTheBindAngleAndGrowingAway) {
  CostOptions o;
  EXPECT_EQ(angle_cost(1.0, 1.0, true, o), 0.0);
  EXPECT_LT(angle_cost(1.5, 1.0, true, o), angle_cost(1.5, 1.0, false, o));
  EXPECT_NEAR(angle_at(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace sketchlift::gesture
