// api/skeleton_json.cpp
#include "api/skeleton_json.h"

#include <set>

#include "core/errors.h"

namespace sketchlift::api {

nlohmann::json skeleton_json(const rig::Rig& rig, const std::vector<Vec3>& positions) {
  if (positions.size() != rig.joints.size())
    throw InvalidInput("/joints", "one position per joint is required");
  std::set<std::string> names;
  nlohmann::json joints = nlohmann::json::array();
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    const rig::Joint& joint = rig.joints[j];
    if (!names.insert(joint.name).second)
      throw InvalidInput("/joints/" + std::to_string(j) + "/name",
                         "joint name \"" + joint.name + "\" repeats");
    nlohmann::json e;
    e["name"] = joint.name;
    e["parent"] = joint.parent < 0 ? nlohmann::json(nullptr)
                                   : nlohmann::json(rig.joints[joint.parent].name);
    e["position"] = {positions[j].x(), positions[j].y(), positions[j].z()};
    joints.push_back(std::move(e));
  }
  return {{"joints", std::move(joints)}};
}

}  // namespace sketchlift::api
