// api/contour_svg.cpp
#include "api/contour_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/errors.h"

namespace sketchlift::api {
namespace {

/// Fixed-point with `decimals` digits, trailing zeros and "-0" removed.
std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

}  // namespace

std::string contour_svg(const std::vector<contour::ContourPolyline>& polylines, double width,
                        double height, const ContourSvgOptions& options) {
  if (!std::isfinite(width) || !std::isfinite(height) || width <= 0 || height <= 0)
    throw InvalidInput("/height", "SVG page size must be positive");
  const int d = std::clamp(options.decimals, 0, 9);
  std::ostringstream out;
  const std::string w = number(width, d), h = number(height, d);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" viewBox=\"0 0 " << w << " " << h << "\">\n";
  out << "<g fill=\"none\" stroke=\"#000\" stroke-width=\"" << number(options.stroke_width, 3)
      << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  for (const auto& line : polylines) {
    if (line.points.size() < 2) continue;
    out << "<path d=\"";
    for (size_t i = 0; i < line.points.size(); ++i)
      out << (i == 0 ? "M" : " L") << number(line.points[i].x(), d) << " "
          << number(line.points[i].y(), d);
    if (line.closed) out << " Z";
    out << "\"/>\n";
  }
  out << "</g>\n</svg>\n";
  return out.str();
}

}  // namespace sketchlift::api
