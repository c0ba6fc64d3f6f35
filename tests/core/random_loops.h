// tests/core/random_loops.h — star-shaped loops on curved height fields from a seeded
// generator (tests only): issue 11's "any closed curve a designer draws".
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad::test {

inline constexpr double kPi = std::numbers::pi;

/// One generated loop and what made it, for the failure message.
struct RandomLoop {
  Polyline3 points;
  std::string recipe;
};

/// A smooth height field z = h(x, y) of one of four kinds: a saddle, a dome, a ridge and a
/// sum of waves, scaled by `amplitude`.
inline double height(int kind, double amplitude, double x, double y) {
  switch (kind) {
    case 0: return amplitude * 0.5 * (x * x - y * y);
    case 1: return amplitude * (1 - 0.5 * (x * x + y * y));
    case 2: return amplitude * std::sin(1.3 * x + 0.4);
    default: return amplitude * 0.5 * (std::sin(2 * x) * std::cos(1.5 * y) + 0.3 * x);
  }
}

/// A star-shaped loop about the origin: with no corners, a radius 1 + sum of lobes
/// (a_k cos(k t + p_k), k = 2..5); with c corners at random angles, c sides bulging in or out
/// between them (a corner only where neighbouring sides meet at an angle). Sampled every
/// `step` along t, lifted onto a height field.
inline RandomLoop random_loop(std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  RandomLoop out;
  const int corners = std::uniform_int_distribution<int>(0, 8)(rng);
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  const double amplitude = 0.1 + 0.5 * u01(rng);
  const double aspect = 0.4 + 0.6 * u01(rng);  // squash in y: thin shapes too
  std::ostringstream recipe;
  recipe << corners << " corners, height field " << kind << " amplitude " << amplitude
         << ", aspect " << aspect;

  std::vector<double> radius_of;  // sampled r(t)
  const int samples = 240;
  if (corners == 0) {
    std::vector<double> a(6, 0), p(6, 0);
    for (int k = 2; k <= 5; ++k) {
      a[k] = 0.3 * u01(rng) / k;
      p[k] = 2 * kPi * u01(rng);
    }
    for (int i = 0; i < samples; ++i) {
      const double t = 2 * kPi * i / samples;
      double r = 1;
      for (int k = 2; k <= 5; ++k) r += a[k] * std::cos(k * t + p[k]);
      radius_of.push_back(r);
    }
  } else {
    std::vector<double> at(corners);
    for (double& t : at) t = 2 * kPi * u01(rng);
    std::sort(at.begin(), at.end());
    std::vector<double> corner_r(corners), bulge(corners);
    for (int c = 0; c < corners; ++c) {
      corner_r[c] = 0.7 + 0.6 * u01(rng);
      bulge[c] = 0.4 * (u01(rng) - 0.4);  // side c, from corner c to c+1
    }
    for (int i = 0; i < samples; ++i) {
      const double t = 2 * kPi * i / samples;
      int c = corners - 1;  // the side t lies on: from corner c to corner c+1
      for (int k = 0; k < corners; ++k)
        if (at[k] <= t) c = k;
      const int d = (c + 1) % corners;
      double span = at[d] - at[c];
      if (span <= 0) span += 2 * kPi;
      double s = t - at[c];
      if (s < 0) s += 2 * kPi;
      const double f = s / span;
      radius_of.push_back((1 - f) * corner_r[c] + f * corner_r[d] + bulge[c] * std::sin(kPi * f));
    }
  }
  for (int i = 0; i < samples; ++i) {
    const double t = 2 * kPi * i / samples;
    const double x = radius_of[i] * std::cos(t), y = aspect * radius_of[i] * std::sin(t);
    out.points.emplace_back(x, y, height(kind, amplitude, x, y));
  }
  out.recipe = recipe.str();
  return out;
}

}  // namespace sketchlift::quad::test
