// tests/core/canvas_request_body.h — a canvas test scene as a POST /v1/build-canvas body.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "tests/core/canvas_fixtures.h"

namespace sketchlift::canvas::testing {

/// {"drawing": {"strokes": ...}, "skeleton": {"joints": ...}} (closed strokes repeat their
/// first point, as the strokes JSON form says).
inline nlohmann::json request_json(const Scene& scene) {
  nlohmann::json strokes = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.drawing.strokes.size(); ++i) {
    nlohmann::json s = nlohmann::json::array();
    for (const Vec2& p : scene.drawing.strokes[i]) s.push_back({p.x(), p.y()});
    if (scene.drawing.closed[i]) s.push_back(s.front());
    strokes.push_back(std::move(s));
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const JointInput& j : scene.joints)
    joints.push_back({{"name", j.name},
                      {"parent", j.has_parent ? nlohmann::json(j.parent) : nlohmann::json(nullptr)},
                      {"position", {j.position.x(), j.position.y(), j.position.z()}}});
  return {{"drawing", {{"strokes", strokes}}}, {"skeleton", {{"joints", joints}}}};
}

}  // namespace sketchlift::canvas::testing
