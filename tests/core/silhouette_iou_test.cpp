#include "core/eval/silhouette_iou.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::eval {
namespace {

TEST(SilhouetteIoU, IdenticalMeshesAgreeEverywhere) {
  const TriangleMesh s = testing::icosphere(3);
  const SilhouetteIoU r = silhouette_iou(s, s);
  EXPECT_EQ(r.per_view.size(), default_novel_views().size());
  EXPECT_DOUBLE_EQ(r.mean, 1.0);
  EXPECT_DOUBLE_EQ(r.min, 1.0);
}

TEST(SilhouetteIoU, ConcentricSpheresGiveTheAreaRatio) {
  const TriangleMesh a = testing::icosphere(4, 1.0);
  const TriangleMesh b = testing::icosphere(4, 0.8);
  SilhouetteOptions o;
  o.resolution = 400;
  const SilhouetteIoU r = silhouette_iou(a, b, o);
  EXPECT_NEAR(r.mean, 0.64, 0.015);
  for (double v : r.per_view) EXPECT_NEAR(v, 0.64, 0.02);
}

TEST(SilhouetteIoU, SideBySideBoxesHalfOverlap) {
  // A cylinder seen from the front is a rectangle; shifted by half its width: IoU 1/3.
  const TriangleMesh a = testing::cylinder(64, 1, 1.0, 2.0, true);
  TriangleMesh b = a;
  for (auto& v : b.vertices) v.x() += 1.0;
  SilhouetteOptions o;
  o.resolution = 600;
  o.views = {{0, 0, 0}};
  const SilhouetteIoU r = silhouette_iou(a, b, o);
  EXPECT_NEAR(r.mean, 1.0 / 3.0, 0.01);
  EXPECT_THROW(silhouette_iou(a, TriangleMesh{}, o), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::eval
