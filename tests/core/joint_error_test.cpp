#include "core/eval/joint_error.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace sketchlift::eval {
namespace {

TEST(JointError, TranslationIsAlignedAwayThenErrorIsAFractionOfHeight) {
  const std::vector<Vec3> ref = {{0, 0, 0}, {0, 2, 0}, {1, 2, 0}};
  std::vector<Vec3> est = ref;
  for (auto& p : est) p += Vec3(5, -3, 1);
  EXPECT_NEAR(joint_error(est, ref, 2.0).mean, 0.0, 1e-12);
  est[2] += Vec3(0.3, 0, 0);  // one joint off by 0.3: centroid shifts by 0.1 in x
  const JointError e = joint_error(est, ref, 2.0);
  EXPECT_NEAR(e.per_joint[0], 0.1 / 2.0, 1e-12);
  EXPECT_NEAR(e.per_joint[2], 0.2 / 2.0, 1e-12);
  EXPECT_NEAR(e.mean, (0.1 + 0.1 + 0.2) / 3.0 / 2.0, 1e-12);
  EXPECT_NEAR(e.max, 0.1, 1e-12);
  const JointError raw = joint_error(est, ref, 2.0, {false});
  EXPECT_NEAR(raw.per_joint[0], Vec3(5, -3, 1).norm() / 2.0, 1e-12);
}

TEST(JointError, HeightAndBadInput) {
  EXPECT_DOUBLE_EQ(character_height({{0, -1, 0}, {3, 4, 0}}, Vec3(0, 2, 0)), 5.0);
  EXPECT_THROW(joint_error({{0, 0, 0}}, {}, 1.0), InvalidInput);
  EXPECT_THROW(joint_error({{0, 0, 0}}, {{0, 0, 0}}, 0.0), InvalidInput);
  EXPECT_THROW(joint_error({{NAN, 0, 0}}, {{0, 0, 0}}, 1.0), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::eval
