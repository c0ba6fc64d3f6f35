// tests/core/canvas_fixtures.h — small drawings with posed skeletons for the canvas tests,
// built in code: an arm crossing in front of a torso, a leg behind another, a bent arm.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "core/canvas/skeleton.h"
#include "core/sketch/drawing.h"

namespace sketchlift::canvas::testing {

struct Scene {
  Drawing drawing;
  std::vector<JointInput> joints;
};

inline JointInput joint(const std::string& name, const std::string& parent, double x, double y, double z) {
  JointInput j;
  j.name = name;
  j.parent = parent;
  j.has_parent = !parent.empty();
  j.position = Vec3(x, y, z);
  return j;
}

inline void add(Drawing& d, Polyline2 line, bool closed) {
  d.strokes.push_back(std::move(line));
  d.closed.push_back(closed);
}

/// A torso (x 70..130, y 40..200) with an arm band (y 110..130, x 30..170) drawn in front of
/// it: the torso's sides stop at the band (T-junctions), the band is one closed stroke.
/// Strokes: 0 torso left upper, 1 torso left lower, 2 torso right upper, 3 torso right
/// lower, 4 torso top, 5 torso bottom, 6 arm band. Bones: 0 lower torso (hip -> chest),
/// 1 upper torso (chest -> neck), 2 a clavicle chest -> shoulder behind the arm, 3 the arm
/// shoulder -> hand, crossing in front of the torso.
inline Scene arm_across_body() {
  Scene s;
  add(s.drawing, {{70, 40}, {70, 110}}, false);
  add(s.drawing, {{70, 130}, {70, 200}}, false);
  add(s.drawing, {{130, 40}, {130, 110}}, false);
  add(s.drawing, {{130, 130}, {130, 200}}, false);
  add(s.drawing, {{70, 40}, {130, 40}}, false);
  add(s.drawing, {{70, 200}, {130, 200}}, false);
  add(s.drawing, {{30, 110}, {170, 110}, {170, 130}, {30, 130}}, true);
  s.joints = {joint("hip", "", 100, 195, 50), joint("chest", "hip", 100, 120, 50),
              joint("neck", "chest", 100, 45, 50), joint("shoulder", "chest", 40, 120, 60),
              joint("hand", "shoulder", 160, 120, 20)};
  return s;
}

/// Two legs hanging from a pelvis: the front one (x 75..105) drawn whole as a closed
/// rectangle, the back one (x 100..130, deeper) only where it shows: one open stroke
/// (105,40) -> (130,40) -> (130,210) -> (105,210) whose ends meet the front leg (T-junctions).
/// Strokes: 0 front leg, 1 back leg. Bones: 0 front (pelvis -> foot_f), 1 back (pelvis -> foot_b).
inline Scene leg_behind_leg() {
  Scene s;
  add(s.drawing, {{75, 40}, {105, 40}, {105, 210}, {75, 210}}, true);
  add(s.drawing, {{105, 40}, {130, 40}, {130, 210}, {105, 210}}, false);
  s.joints = {joint("pelvis", "", 102, 30, 50), joint("foot_f", "pelvis", 90, 205, 40),
              joint("foot_b", "pelvis", 116, 205, 60)};
  return s;
}

/// A round head (centre (100, 60), radius 40) drawn as two strokes that meet end to end:
/// 0 the top arc (from 200 to 340 degrees, y down, so over the top), 1 the rest of the circle
/// round the chin; 2-5 the sides of two arms hanging at x 10..30 and 170..190. Bones: 0 a
/// short head bone neck (100, 110) -> (100, 95), nearest the viewer; deeper, 1 and 3 the
/// shoulders from the neck out to x 20 and 180, 2 and 4 the arms down to y 290.
inline Scene two_stroke_head() {
  Scene s;
  constexpr double kPi = 3.14159265358979323846;
  auto arc = [&](double from_deg, double to_deg) {
    Polyline2 line;
    for (int k = 0; k <= 40; ++k) {
      const double a = (from_deg + (to_deg - from_deg) * k / 40.0) * kPi / 180.0;
      line.push_back(Vec2(100 + 40 * std::cos(a), 60 + 40 * std::sin(a)));
    }
    return line;
  };
  add(s.drawing, arc(200, 340), false);
  add(s.drawing, arc(340, 560), false);
  add(s.drawing, {{10, 105}, {10, 300}}, false);
  add(s.drawing, {{30, 130}, {30, 300}}, false);
  add(s.drawing, {{190, 105}, {190, 300}}, false);
  add(s.drawing, {{170, 130}, {170, 300}}, false);
  s.joints = {joint("neck", "", 100, 110, 50),         joint("head", "neck", 100, 95, 40),
              joint("shoulder_l", "neck", 20, 115, 70), joint("hand_l", "shoulder_l", 20, 290, 70),
              joint("shoulder_r", "neck", 180, 115, 70), joint("hand_r", "shoulder_r", 180, 290, 70)};
  return s;
}

/// A straight two-bone arm (shoulder (40,100) -> elbow (120,100) -> hand (200,100), all at
/// depth 50) inside one closed outline: a 30-wide band with half-disc ends.
inline Scene straight_arm() {
  Scene s;
  Polyline2 outline;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k <= 16; ++k) {  // right half-disc around (200, 100)
    const double a = -pi / 2 + pi * k / 16;
    outline.push_back({200 + 15 * std::cos(a), 100 + 15 * std::sin(a)});
  }
  for (int k = 0; k <= 16; ++k) {  // left half-disc around (40, 100)
    const double a = pi / 2 + pi * k / 16;
    outline.push_back({40 + 15 * std::cos(a), 100 + 15 * std::sin(a)});
  }
  add(s.drawing, outline, true);
  s.joints = {joint("shoulder", "", 40, 100, 50), joint("elbow", "shoulder", 120, 100, 50),
              joint("hand", "elbow", 200, 100, 50)};
  return s;
}

}  // namespace sketchlift::canvas::testing
