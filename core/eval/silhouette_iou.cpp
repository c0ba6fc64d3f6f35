// core/eval/silhouette_iou.cpp
#include "core/eval/silhouette_iou.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace sketchlift::eval {

std::vector<contour::ViewAngles> default_novel_views() {
  std::vector<contour::ViewAngles> v;
  for (int k = 0; k < 8; ++k) v.push_back({45.0 * k, 15.0, 0.0});
  v.push_back({30.0, 60.0, 0.0});
  v.push_back({210.0, -45.0, 0.0});
  return v;
}

Mask rasterize_silhouette(const TriangleMesh& mesh, const contour::OrthoView& view, int width,
                          int height) {
  Mask m;
  m.width = width;
  m.height = height;
  m.pixels.assign(static_cast<size_t>(width) * height, 0);
  std::vector<Vec2> p(mesh.vertices.size());
  for (size_t v = 0; v < p.size(); ++v) p[v] = view.to_drawing(mesh.vertices[v]).head<2>();
  for (const auto& t : mesh.triangles) {
    const Vec2 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0.0) continue;
    const double s = area > 0 ? 1.0 : -1.0;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    auto edge = [&](const Vec2& u, const Vec2& v, double x, double y) {
      return s * ((v.x() - u.x()) * (y - u.y()) - (v.y() - u.y()) * (x - u.x()));
    };
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        if (edge(a, b, px, py) >= 0 && edge(b, c, px, py) >= 0 && edge(c, a, px, py) >= 0)
          m.pixels[static_cast<size_t>(y) * width + x] = 1;
      }
  }
  return m;
}

SilhouetteFrame silhouette_frame(const TriangleMesh& a, const TriangleMesh& b,
                                 const contour::ViewAngles& angles, int resolution) {
  SilhouetteFrame f;
  f.view.rotation = contour::view_rotation(angles);
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const TriangleMesh* m : {&a, &b})
    for (const Vec3& v : m->vertices) {
      const Vec3 q = f.view.rotation * v;
      if (!q.allFinite()) throw InvalidInput("/mesh", "mesh vertices must be finite");
      lo = lo.cwiseMin(q.head<2>());
      hi = hi.cwiseMax(q.head<2>());
    }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const int margin = 2;
  f.view.scale = (resolution - 2 * margin) / extent;
  f.view.offset = Vec3(margin - f.view.scale * lo.x(), margin - f.view.scale * lo.y(), 0.0);
  f.width = static_cast<int>(std::ceil(f.view.scale * (hi.x() - lo.x()))) + 2 * margin;
  f.height = static_cast<int>(std::ceil(f.view.scale * (hi.y() - lo.y()))) + 2 * margin;
  return f;
}

SilhouetteIoU silhouette_iou(const TriangleMesh& a, const TriangleMesh& b,
                             const SilhouetteOptions& options) {
  if (a.triangles.empty() || b.triangles.empty())
    throw InvalidInput("/mesh", "silhouette comparison needs two non-empty meshes");
  if (options.resolution < 8 || options.resolution > 4096)
    throw InvalidInput("/resolution", "resolution must be in [8, 4096]");
  const std::vector<contour::ViewAngles> views =
      options.views.empty() ? default_novel_views() : options.views;
  SilhouetteIoU out;
  out.min = 1.0;
  for (const auto& angles : views) {
    const SilhouetteFrame frame = silhouette_frame(a, b, angles, options.resolution);
    const contour::OrthoView& view = frame.view;
    const int w = frame.width, h = frame.height;
    const Mask ma = rasterize_silhouette(a, view, w, h);
    const Mask mb = rasterize_silhouette(b, view, w, h);
    size_t inter = 0, uni = 0;
    for (size_t i = 0; i < ma.pixels.size(); ++i) {
      inter += ma.pixels[i] & mb.pixels[i];
      uni += ma.pixels[i] | mb.pixels[i];
    }
    const double iou = uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
    out.per_view.push_back(iou);
    out.mean += iou;
    out.min = std::min(out.min, iou);
  }
  out.mean /= static_cast<double>(views.size());
  return out;
}

}  // namespace sketchlift::eval
