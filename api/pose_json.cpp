// api/pose_json.cpp
#include "api/pose_json.h"

#include <cmath>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;

Vec3 read_vec3(const json& v, const std::string& at) {
  if (!v.is_array() || v.size() != 3)
    throw InvalidInput(at, "expected an array of 3 numbers");
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number()) throw InvalidInput(at + "/" + std::to_string(k), "expected a number");
    out[k] = v[k].get<double>();
    if (!std::isfinite(out[k])) throw InvalidInput(at + "/" + std::to_string(k), "not finite");
  }
  return out;
}

int read_joint(const json& v, const rig::Rig& rig, const std::string& at) {
  const int n = static_cast<int>(rig.joints.size());
  if (v.is_number_integer()) {
    const long long j = v.get<long long>();
    if (j < 0 || j >= n)
      throw InvalidInput(at, "joint index " + std::to_string(j) + " is out of range (rig has " +
                                 std::to_string(n) + " joints)");
    return static_cast<int>(j);
  }
  if (v.is_string()) {
    const int j = rig::find_joint(rig, v.get<std::string>());
    if (j < 0) throw InvalidInput(at, "the rig has no joint named \"" + v.get<std::string>() + "\"");
    return j;
  }
  throw InvalidInput(at, "expected a joint name or a 0-based joint index");
}

const char* frame_name(rig::RotationFrame f) {
  switch (f) {
    case rig::RotationFrame::Local: return "local";
    case rig::RotationFrame::World: return "world";
    case rig::RotationFrame::Node: return "node";
  }
  return "local";
}

json number_array(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int k = 0; k < v.size(); ++k) a.push_back(v[k] == 0.0 ? 0.0 : v[k]);  // no "-0.0"
  return a;
}

}  // namespace

rig::Pose read_pose_json(const json& value, const rig::Rig& rig, const std::string& pointer) {
  if (!value.is_object()) throw InvalidInput(pointer.empty() ? "" : pointer, "a pose must be a JSON object");
  for (const auto& [key, _] : value.items())
    if (key != "joints" && key != "root")
      throw InvalidInput(pointer + "/" + key, "unknown member \"" + key + "\" (expected joints, root)");
  rig::Pose pose;
  if (value.contains("root")) {
    const json& root = value["root"];
    const std::string at = pointer + "/root";
    if (!root.is_object()) throw InvalidInput(at, "expected an object");
    for (const auto& [key, _] : root.items())
      if (key != "translation")
        throw InvalidInput(at + "/" + key, "unknown member \"" + key + "\" (expected translation)");
    if (root.contains("translation"))
      pose.root_translation = read_vec3(root["translation"], at + "/translation");
  }
  if (!value.contains("joints")) return pose;
  const json& joints = value["joints"];
  if (!joints.is_array()) throw InvalidInput(pointer + "/joints", "expected an array");
  std::vector<int> seen(rig.joints.size(), -1);
  for (size_t k = 0; k < joints.size(); ++k) {
    const json& e = joints[k];
    const std::string at = pointer + "/joints/" + std::to_string(k);
    if (!e.is_object()) throw InvalidInput(at, "expected an object");
    for (const auto& [key, _] : e.items())
      if (key != "joint" && key != "frame" && key != "axis" && key != "degrees" &&
          key != "quaternion")
        throw InvalidInput(at + "/" + key, "unknown member \"" + key +
                                               "\" (expected joint, frame, axis, degrees, quaternion)");
    if (!e.contains("joint")) throw InvalidInput(at + "/joint", "missing joint");
    rig::JointRotation r;
    r.joint = read_joint(e["joint"], rig, at + "/joint");
    if (seen[r.joint] >= 0)
      throw InvalidInput(at + "/joint", "joint " + rig.joints[r.joint].name +
                                            " is already posed by /joints/" +
                                            std::to_string(seen[r.joint]));
    seen[r.joint] = static_cast<int>(k);
    if (e.contains("frame")) {
      const json& f = e["frame"];
      if (!f.is_string()) throw InvalidInput(at + "/frame", "expected \"local\", \"world\" or \"node\"");
      const std::string s = f.get<std::string>();
      if (s == "local") r.frame = rig::RotationFrame::Local;
      else if (s == "world") r.frame = rig::RotationFrame::World;
      else if (s == "node") r.frame = rig::RotationFrame::Node;
      else throw InvalidInput(at + "/frame", "unknown frame \"" + s + "\" (expected local, world or node)");
    }
    const bool has_q = e.contains("quaternion");
    const bool has_axis = e.contains("axis") || e.contains("degrees");
    if (has_q == has_axis)
      throw InvalidInput(at, "give either axis and degrees, or quaternion");
    if (has_q) {
      const json& q = e["quaternion"];
      const std::string qa = at + "/quaternion";
      if (!q.is_array() || q.size() != 4) throw InvalidInput(qa, "expected [x, y, z, w]");
      double c[4];
      for (int i = 0; i < 4; ++i) {
        if (!q[i].is_number()) throw InvalidInput(qa + "/" + std::to_string(i), "expected a number");
        c[i] = q[i].get<double>();
        if (!std::isfinite(c[i])) throw InvalidInput(qa + "/" + std::to_string(i), "not finite");
      }
      r.rotation = Eigen::Quaterniond(c[3], c[0], c[1], c[2]);
      if (r.rotation.norm() < 1e-12) throw InvalidInput(qa, "quaternion must not be zero");
      r.rotation.normalize();
    } else {
      if (!e.contains("axis")) throw InvalidInput(at + "/axis", "missing axis");
      if (!e.contains("degrees")) throw InvalidInput(at + "/degrees", "missing degrees");
      const Vec3 axis = read_vec3(e["axis"], at + "/axis");
      if (!e["degrees"].is_number()) throw InvalidInput(at + "/degrees", "expected a number");
      const double deg = e["degrees"].get<double>();
      if (!std::isfinite(deg)) throw InvalidInput(at + "/degrees", "not finite");
      r.rotation = rig::axis_angle(axis, deg * M_PI / 180.0, at + "/axis");
    }
    pose.rotations.push_back(r);
  }
  return pose;
}

rig::Pose parse_pose_json(std::string_view text, const rig::Rig& rig, const std::string& pointer) {
  json value;
  try {
    value = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ParseError(pointer, "malformed pose JSON at byte " + std::to_string(e.byte));
  } catch (const json::out_of_range&) {  // a literal outside a double's range, e.g. 1e400
    throw InvalidInput(pointer, "a number of the pose is out of range (not a finite double)");
  } catch (const json::exception& e) {
    throw ParseError(pointer, std::string("malformed pose JSON: ") + e.what());
  }
  return read_pose_json(value, rig, pointer);
}

json write_pose_json(const rig::Pose& pose, const rig::Rig& rig) {
  json out = json::object();
  json joints = json::array();
  for (const auto& r : pose.rotations) {
    json e = json::object();
    if (r.joint >= 0 && r.joint < static_cast<int>(rig.joints.size()) &&
        !rig.joints[r.joint].name.empty())
      e["joint"] = rig.joints[r.joint].name;
    else
      e["joint"] = r.joint;
    e["frame"] = frame_name(r.frame);
    Eigen::Quaterniond q = r.rotation.normalized();
    if (r.frame == rig::RotationFrame::Node) {
      e["quaternion"] = number_array(Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()));
    } else {
      if (q.w() < 0) q.coeffs() *= -1.0;  // angle in [0, 180]
      const double s = q.vec().norm();
      const double deg = 2.0 * std::atan2(s, q.w()) * 180.0 / M_PI;
      const Vec3 axis = s > 1e-15 ? Vec3(q.vec() / s) : Vec3::UnitX();
      e["axis"] = number_array(axis);
      e["degrees"] = s > 1e-15 ? deg : 0.0;
    }
    joints.push_back(std::move(e));
  }
  out["joints"] = std::move(joints);
  out["root"] = {{"translation", number_array(pose.root_translation)}};
  return out;
}

}  // namespace sketchlift::api
