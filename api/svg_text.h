// api/svg_text.h — the text pieces every SVG writer of api/ shares: numbers, escaping, colours.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

namespace sketchlift::api::svg {

/// Fixed two decimals; non-finite values and "-0.00" are written "0.00", so output is stable.
inline std::string num(double x) {
  if (!std::isfinite(x)) x = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  std::string s = buf;
  if (s == "-0.00") s = "0.00";
  return s;
}

/// Text safe inside an element or a double-quoted attribute.
inline std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

/// Well-separated hues for index i: golden-angle steps around the colour wheel.
inline std::string hue_colour(int i) {
  char b[32];
  std::snprintf(b, sizeof b, "hsl(%.0f,75%%,45%%)", std::fmod(i * 137.508, 360.0));
  return b;
}

}  // namespace sketchlift::api::svg
