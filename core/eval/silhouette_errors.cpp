// core/eval/silhouette_errors.cpp
#include "core/eval/silhouette_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace sketchlift::eval {
namespace {

/// The label of the front-most triangle over each pixel centre, -1 where none is.
std::vector<int> rasterize_labels(const TriangleMesh& mesh, const std::vector<int>& labels,
                                  const contour::OrthoView& view, int width, int height) {
  std::vector<int> label(static_cast<size_t>(width) * height, -1);
  std::vector<double> depth(label.size(), std::numeric_limits<double>::infinity());
  std::vector<Vec3> p(mesh.vertices.size());
  for (size_t v = 0; v < p.size(); ++v) p[v] = view.to_drawing(mesh.vertices[v]);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0.0) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric weights, the same sign as the area inside (either orientation).
        const double l0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double l1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double l2 = 1.0 - l0 - l1;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * a.z() + l1 * b.z() + l2 * c.z();
        const size_t i = static_cast<size_t>(y) * width + x;
        if (z < depth[i]) depth[i] = z, label[i] = labels[f];
      }
  }
  return label;
}

void check_labels(const TriangleMesh& m, const std::vector<int>& labels, int count, const char* pointer) {
  if (labels.size() != m.triangles.size())
    throw InvalidInput(pointer, "one label per triangle expected");
  for (int l : labels)
    if (l < 0 || l >= count) throw InvalidInput(pointer, "label out of range: " + std::to_string(l));
}

}  // namespace

double SilhouetteErrors::iou() const {
  return union_pixels == 0 ? 1.0 : static_cast<double>(intersection) / static_cast<double>(union_pixels);
}

double SilhouetteErrors::iou_without_errors_of(const std::vector<int>& labels) const {
  long gained = 0, removed = 0;
  for (int l : labels) {
    if (l < 0 || l >= static_cast<int>(only_a.size())) continue;
    gained += only_b[l];
    removed += only_a[l];
  }
  const long u = union_pixels - removed;
  return u <= 0 ? 1.0 : static_cast<double>(intersection + gained) / static_cast<double>(u);
}

std::vector<SilhouetteErrors> silhouette_errors(const TriangleMesh& a, const std::vector<int>& a_labels,
                                                const TriangleMesh& b, const std::vector<int>& b_labels,
                                                int labels, const SilhouetteOptions& options) {
  if (a.triangles.empty() || b.triangles.empty())
    throw InvalidInput("/mesh", "silhouette comparison needs two non-empty meshes");
  if (options.resolution < 8 || options.resolution > 4096)
    throw InvalidInput("/resolution", "resolution must be in [8, 4096]");
  check_labels(a, a_labels, labels, "/a_labels");
  check_labels(b, b_labels, labels, "/b_labels");
  const std::vector<contour::ViewAngles> views =
      options.views.empty() ? default_novel_views() : options.views;
  std::vector<SilhouetteErrors> out;
  for (const auto& angles : views) {
    const SilhouetteFrame frame = silhouette_frame(a, b, angles, options.resolution);
    const std::vector<int> la = rasterize_labels(a, a_labels, frame.view, frame.width, frame.height);
    const std::vector<int> lb = rasterize_labels(b, b_labels, frame.view, frame.width, frame.height);
    SilhouetteErrors e;
    e.only_a.assign(labels, 0);
    e.only_b.assign(labels, 0);
    for (size_t i = 0; i < la.size(); ++i) {
      const bool ia = la[i] >= 0, ib = lb[i] >= 0;
      e.intersection += ia && ib;
      e.union_pixels += ia || ib;
      if (ia && !ib) ++e.only_a[la[i]];
      if (ib && !ia) ++e.only_b[lb[i]];
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace sketchlift::eval
