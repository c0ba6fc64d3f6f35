#include "core/contour/view.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/errors.h"

namespace sketchlift::contour {
namespace {

void expect_vec(const Vec3& a, const Vec3& b) { EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a.transpose(); }

TEST(View, FrontViewIsTheGltfMapping) {
  const Eigen::Matrix3d r = view_rotation({});
  expect_vec(r * Vec3::UnitX(), Vec3(1, 0, 0));
  expect_vec(r * Vec3::UnitY(), Vec3(0, -1, 0));
  expect_vec(r * Vec3::UnitZ(), Vec3(0, 0, -1));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(View, YawPitchRollMeanings) {
  // yaw 90: the camera sits on +X, so +X points at the viewer (depth -1) and +Z goes left
  const Eigen::Matrix3d yaw = view_rotation({90, 0, 0});
  expect_vec(yaw * Vec3::UnitX(), Vec3(0, 0, -1));
  expect_vec(yaw * Vec3::UnitZ(), Vec3(-1, 0, 0));
  // pitch 90: looking straight down, +Y points at the viewer, +Z (front) goes down the page.
  const Eigen::Matrix3d pitch = view_rotation({0, 90, 0});
  expect_vec(pitch * Vec3::UnitY(), Vec3(0, 0, -1));
  expect_vec(pitch * Vec3::UnitZ(), Vec3(0, 1, 0));
  // roll 90: the drawing turns clockwise, so model +X (right) points down the page.
  const Eigen::Matrix3d roll = view_rotation({0, 0, 90});
  expect_vec(roll * Vec3::UnitX(), Vec3(0, 1, 0));
  EXPECT_THROW(view_rotation({NAN, 0, 0}), InvalidInput);
}

TEST(View, FitMapsTheVerticalExtentToTheHeightWithMargins) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {1, 2, 0.5}, {-1, 1, -0.5}};
  const FittedView fit = fit_view(view_rotation({}), pts, {400.0, 0.05});
  EXPECT_DOUBLE_EQ(fit.view.scale, 360.0 / 2.0);
  EXPECT_DOUBLE_EQ(fit.height, 400.0);
  EXPECT_NEAR(fit.width, 180.0 * 2 + 40.0, 1e-9);
  expect_vec(fit.view.to_drawing({0, 2, 0.5}), Vec3(20.0 + 180.0, 20.0, 0.0));  // top, nearest
  expect_vec(fit.view.to_drawing({0, 0, 0}), Vec3(200.0, 380.0, 90.0));
  const Eigen::Vector4d h = fit.view.matrix() * Eigen::Vector4d(-1, 1, -0.5, 1);
  expect_vec(h.head<3>(), fit.view.to_drawing({-1, 1, -0.5}));
  EXPECT_THROW(fit_view(view_rotation({}), {{0, 0, 0}, {1, 0, 0}}), InvalidInput);
  EXPECT_THROW(fit_view(view_rotation({}), pts, {-3.0, 0.05}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::contour
