// core/contour/view.cpp
#include "core/contour/view.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace sketchlift::contour {
namespace {
double radians(double deg) { return deg * M_PI / 180.0; }
}  // namespace

Eigen::Matrix3d view_rotation(const ViewAngles& a) {
  if (!std::isfinite(a.yaw_deg) || !std::isfinite(a.pitch_deg) || !std::isfinite(a.roll_deg))
    throw InvalidInput("/view", "view angles must be finite");
  const Eigen::Matrix3d gltf_to_drawing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(radians(a.roll_deg), Vec3::UnitZ()).matrix();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(radians(a.pitch_deg), Vec3::UnitX()).matrix();
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(radians(-a.yaw_deg), Vec3::UnitY()).matrix();
  return roll * gltf_to_drawing * pitch * yaw;
}

Eigen::Matrix4d OrthoView::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = offset;
  return m;
}

FittedView fit_view(const Eigen::Matrix3d& rotation, const std::vector<Vec3>& points,
                    const FitOptions& options) {
  if (!std::isfinite(options.height_px) || options.height_px <= 0.0)
    throw InvalidInput("/height", "height must be a positive number of drawing units");
  if (!std::isfinite(options.margin) || options.margin < 0.0 || options.margin >= 0.5)
    throw InvalidInput("/margin", "margin must be in [0, 0.5)");
  if (points.empty()) throw InvalidInput("/mesh", "nothing to fit: the mesh has no vertices");
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : points) {
    if (!p.allFinite()) throw InvalidInput("/mesh", "mesh vertices must be finite");
    const Vec3 q = rotation * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double extent = hi.y() - lo.y();
  if (!(extent > 1e-12 * (1.0 + hi.cwiseAbs().maxCoeff())))
    throw InvalidInput("/mesh", "the model has no vertical extent in this view");
  const double m = options.margin * options.height_px;
  FittedView fit;
  fit.view.rotation = rotation;
  fit.view.scale = (options.height_px - 2.0 * m) / extent;
  fit.view.offset = Vec3(m, m, 0.0) - fit.view.scale * lo;
  fit.height = options.height_px;
  fit.width = fit.view.scale * (hi.x() - lo.x()) + 2.0 * m;
  return fit;
}

TriangleMesh to_drawing(const TriangleMesh& mesh, const OrthoView& view) {
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) out.vertices.push_back(view.to_drawing(p));
  return out;
}

}  // namespace sketchlift::contour
