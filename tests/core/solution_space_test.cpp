// tests/core/solution_space_test.cpp — the potential joint locations of thesis 5.5.1 and
// the enclosure filter that drops tangent locations outside the drawn figure.
#include "core/gesture/solution_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/gesture/contour_samples.h"

namespace sketchlift::gesture {
namespace {

/// A drawing with its samples and spatial indices wired into a CostContext.
struct IndexedDrawing {
  /// Samples and indexes `drawing` once its strokes are in.
  void index() {
    samples = contour_samples(drawing);
    grid = std::make_unique<geometry::PointGrid2>(samples.points, samples.epsilon);
    strokes = std::make_unique<geometry::SegmentIndex2>(drawing.strokes, drawing.closed);
    costs.drawing = &drawing;
    costs.samples = &samples;
    costs.sample_grid = grid.get();
    costs.strokes = strokes.get();
  }
  Drawing drawing;
  ContourSamples samples;
  std::unique_ptr<geometry::PointGrid2> grid;
  std::unique_ptr<geometry::SegmentIndex2> strokes;
  CostContext costs;
};

/// A closed square outline (0,0)-(200,200) drawn as four strokes, and a skeleton of two
/// joints (radius 20) whose root is not a terminal.
struct Square : IndexedDrawing {
  Square() {
    const Vec2 c[4] = {Vec2(0, 0), Vec2(200, 0), Vec2(200, 200), Vec2(0, 200)};
    for (int k = 0; k < 4; ++k) {
      drawing.strokes.push_back({c[k], c[(k + 1) % 4]});
      drawing.closed.push_back(false);
    }
    index();
    skeleton.root = 0;
    skeleton.node_joint = {0, 1};
    skeleton.node_parent = {-1, 0};
    skeleton.node_children = {{1}, {}};
    skeleton.node_length = {0.0, 100.0};
  }
  GestureSkeleton skeleton;
};

bool inside(const Vec2& p) { return p.x() > 0 && p.x() < 200 && p.y() > 0 && p.y() < 200; }

TEST(EscapingRays, NoneFromInsideAClosedOutlineMostFromOutside) {
  Square sq;
  EXPECT_EQ(escaping_rays(sq.costs, Vec2(100, 100), 16), 0);
  EXPECT_EQ(escaping_rays(sq.costs, Vec2(20, 180), 16), 0);
  // From (300, 100) the square subtends 90 degrees: 4 of the 16 rays (22.5 degrees apart,
  // offset by half a step) hit it.
  EXPECT_EQ(escaping_rays(sq.costs, Vec2(300, 100), 16), 12);
  // Next to the outline, outside: half the directions face away from the square.
  EXPECT_GE(escaping_rays(sq.costs, Vec2(100, -20), 16), 8);
}

TEST(SolutionSpace, EnclosureFilterDropsOnlyLocationsOutsideTheFigure) {
  Square sq;
  const std::vector<JointRadius> radii(2, JointRadius{20.0, 20.0, 20.0});
  SolutionSpaceOptions all;
  all.max_contour_candidates = 10000;
  all.max_escaping_rays = -1;
  SolutionSpaceOptions enclosed = all;
  enclosed.max_escaping_rays = 2;
  const auto a = solution_space(sq.costs, sq.skeleton, radii, all);
  const auto e = solution_space(sq.costs, sq.skeleton, radii, enclosed);
  int in_all = 0, out_all = 0, in_enclosed = 0;
  for (int k = 0; k < a[0].grid_begin; ++k) (inside(a[0].list[k].position) ? in_all : out_all)++;
  for (int k = 0; k < e[0].grid_begin; ++k) {
    EXPECT_TRUE(inside(e[0].list[k].position)) << k;
    ++in_enclosed;
  }
  EXPECT_GT(out_all, 0);  // both sides of every sample are tried (5.5.1)
  EXPECT_GT(in_all, 0);
  EXPECT_EQ(in_enclosed, in_all);  // nothing inside is lost
  // The grid locations (occluded joints) are not filtered.
  EXPECT_EQ(e[0].list.size() - e[0].grid_begin, a[0].list.size() - a[0].grid_begin);
}

/// Two closed rectangles (0,0)-(200,60) and (0,64)-(200,124), each one closed stroke: rigid
/// parts drawn as separate shapes with a 4-unit gap between them (RobotExpressive's arms).
struct TwoParts : IndexedDrawing {
  TwoParts() {
    for (double y0 : {0.0, 64.0}) {
      drawing.strokes.push_back({Vec2(0, y0), Vec2(200, y0), Vec2(200, y0 + 60), Vec2(0, y0 + 60)});
      drawing.closed.push_back(true);
    }
    index();
  }
};

TEST(EscapingRays, AJointInTheGapBetweenTwoPartsIsEnclosed) {
  TwoParts f;
  // No ray of 16 runs along the gap: 11.25 degrees off it, a ray meets a part within
  // 2 / tan(11.25 deg) = 10 units.
  EXPECT_EQ(escaping_rays(f.costs, Vec2(100, 62), 16), 0);
  EXPECT_EQ(escaping_rays(f.costs, Vec2(100, 30), 16), 0);
  // 5 units from the gap's mouth the two rays nearest the gap's direction get out.
  EXPECT_EQ(escaping_rays(f.costs, Vec2(195, 62), 16), 2);
}

TEST(SolutionSpace, EnclosureFilterKeepsTheJointBetweenTwoParts) {
  TwoParts f;
  GestureSkeleton skeleton;
  skeleton.root = 0;
  skeleton.node_joint = {0, 1};
  skeleton.node_parent = {-1, 0};
  skeleton.node_children = {{1}, {}};
  skeleton.node_length = {0.0, 100.0};
  // Root radius 2: its tangent locations on the gap's side of either part lie in the gap.
  const std::vector<JointRadius> radii{{2.0, 2.0, 2.0}, {20.0, 20.0, 20.0}};
  SolutionSpaceOptions all;
  all.max_contour_candidates = 10000;
  all.max_escaping_rays = -1;
  SolutionSpaceOptions enclosed = all;
  enclosed.max_escaping_rays = 2;
  const auto a = solution_space(f.costs, skeleton, radii, all);
  const auto e = solution_space(f.costs, skeleton, radii, enclosed);
  auto in_gap = [](const NodeCandidates& nc) {
    int n = 0;
    for (int k = 0; k < nc.grid_begin; ++k) {
      const Vec2& p = nc.list[k].position;
      n += std::abs(p.y() - 62) < 1e-6 && p.x() > 0 && p.x() < 200;
    }
    return n;
  };
  EXPECT_GT(in_gap(a[0]), 0);
  EXPECT_EQ(in_gap(e[0]), in_gap(a[0]));  // every location in the gap survives the filter
}

}  // namespace
}  // namespace sketchlift::gesture
