// api/pose_json.h — the hand-writable JSON form of rig::Pose (core/rig/pose.h):
//
//   { "joints": [ { "joint": "joint_12", "frame": "world", "axis": [0, 0, 1], "degrees": 40 },
//                 { "joint": 3, "frame": "node", "quaternion": [x, y, z, w] } ],
//     "root": { "translation": [x, y, z] } }
//
// `joint`: a joint name (Joint::name; unnamed glTF joints are "joint_<i>", i their index in
// skins[0].joints) or a 0-based index. `frame`: "local" (default), "world" or "node" (see
// pose.h for their meaning). The rotation is either `axis` (3 numbers, not all zero) with
// `degrees`, or `quaternion` [x, y, z, w] (glTF order, non-zero; normalised). `root` and
// `joints` are optional; unknown members are rejected so typos do not pass silently.
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/rig/pose.h"
#include "core/rig/rig.h"

namespace sketchlift::api {

/// Parses pose text. Malformed JSON -> ParseError; a number literal outside a double's range
/// (1e400) and anything else wrong -> InvalidInput with
/// a JSON pointer below `pointer` ("/joints/2/degrees", "/root/translation/1").
rig::Pose parse_pose_json(std::string_view text, const rig::Rig& rig,
                          const std::string& pointer = "");

/// Same as parse_pose_json for an already parsed value.
rig::Pose read_pose_json(const nlohmann::json& value, const rig::Rig& rig,
                         const std::string& pointer = "");

/// The JSON form of `pose`: joints by name; local/world rotations as axis + degrees (angle
/// in [0, 180], identity as axis [1,0,0], 0 degrees), node rotations as quaternions.
/// Deterministic; read_pose_json(write_pose_json(p)) reproduces p's rotations.
nlohmann::json write_pose_json(const rig::Pose& pose, const rig::Rig& rig);

}  // namespace sketchlift::api
