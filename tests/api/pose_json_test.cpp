#include "api/pose_json.h"

#include <gtest/gtest.h>

#include "api/errors.h"
#include "core/errors.h"
#include "tests/api/rig_files.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::api {
namespace {

std::string pointer_of(const std::string& text, const rig::Rig& rig) {
  try {
    parse_pose_json(text, rig);
  } catch (const InvalidInput& e) {
    return e.where().at(0).pointer;
  }
  return "<accepted>";
}

TEST(PoseJson, ReadsNamesIndicesFramesAndBothRotationForms) {
  const rig::Rig rig = testing::two_bone_tube();
  const rig::Pose p = parse_pose_json(R"({
    "joints": [ {"joint": "upper", "frame": "world", "axis": [0, 0, 2], "degrees": 90},
                {"joint": 0, "quaternion": [0, 0, 0, 2]} ],
    "root": {"translation": [1, 2, 3]} })", rig);
  ASSERT_EQ(p.rotations.size(), 2u);
  EXPECT_EQ(p.rotations[0].joint, 1);
  EXPECT_EQ(p.rotations[0].frame, rig::RotationFrame::World);
  EXPECT_NEAR(p.rotations[0].rotation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()))), 0, 1e-12);
  EXPECT_EQ(p.rotations[1].frame, rig::RotationFrame::Local);  // the default
  EXPECT_NEAR(p.rotations[1].rotation.w(), 1.0, 1e-12);       // normalised
  EXPECT_EQ(p.root_translation, Vec3(1, 2, 3));
  // applied: the upper joint turns its tip to -x
  const rig::PosedRig posed = rig::apply_pose(rig, p);
  EXPECT_NEAR((posed.joint_positions[1] - Vec3(1, 3, 3)).norm(), 0, 1e-12);
}

TEST(PoseJson, ErrorsPointAtTheField) {
  const rig::Rig rig = testing::two_bone_tube();
  EXPECT_THROW(parse_pose_json("{\"joints\": [", rig), ParseError);
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": "elbow", "axis": [1,0,0], "degrees": 5}]})", rig),
            "/joints/0/joint");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 2, "axis": [1,0,0], "degrees": 5}]})", rig),
            "/joints/0/joint");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "axis": [0,0,0], "degrees": 5}]})", rig),
            "/joints/0/axis");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "axis": [1,"x",0], "degrees": 5}]})", rig),
            "/joints/0/axis/1");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "axis": [1,0,0]}]})", rig),
            "/joints/0/degrees");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "quaternion": [0,0,0,0]}]})", rig),
            "/joints/0/quaternion");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "frame": "bone", "quaternion": [0,0,0,1]}]})", rig),
            "/joints/0/frame");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "angle": 3, "quaternion": [0,0,0,1]}]})", rig),
            "/joints/0/angle");
  EXPECT_EQ(pointer_of(R"({"joints": [{"joint": 1, "quaternion": [0,0,0,1]},
                                      {"joint": "upper", "quaternion": [0,0,0,1]}]})", rig),
            "/joints/1/joint");
  EXPECT_EQ(pointer_of(R"({"root": {"translation": [0, 1]}})", rig), "/root/translation");
  EXPECT_EQ(pointer_of(R"({"pose": {}})", rig), "/pose");
  EXPECT_EQ(pointer_of(R"([1])", rig), "");
}

TEST(PoseJson, NumberOutOfRangeIs422NotACrash) {
  // Found by fuzz_pose_json (tests/fuzz/corpus/pose_json/crash_number_out_of_range.json):
  // nlohmann's parser throws out_of_range for 1e400, which escaped as an untyped exception.
  const rig::Rig rig = testing::two_bone_tube();
  try {
    parse_pose_json(R"({"joints": [{"joint": 0, "axis": [0, 0, 1], "degrees": 1e400}]})", rig, "/pose");
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/pose");
  }
}

TEST(PoseJson, WriteThenReadReproducesThePose) {
  const rig::Rig rig = testing::two_bone_tube();
  rig::Pose p;
  p.rotations.push_back({1, rig::RotationFrame::World, rig::axis_angle(Vec3(1, 2, 3), 2.5)});
  p.rotations.push_back({0, rig::RotationFrame::Node, rig::axis_angle(Vec3(0, 1, 0), -0.3)});
  p.root_translation = Vec3(0.5, 0, -1);
  const nlohmann::json j = write_pose_json(p, rig);
  EXPECT_EQ(j["joints"][0]["joint"], "upper");
  EXPECT_NEAR(j["joints"][0]["degrees"].get<double>(), 2.5 * 180 / M_PI, 1e-9);
  const rig::Pose q = read_pose_json(j, rig);
  ASSERT_EQ(q.rotations.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(q.rotations[k].frame, p.rotations[k].frame);
    EXPECT_NEAR(q.rotations[k].rotation.angularDistance(p.rotations[k].rotation), 0, 1e-12);
  }
  EXPECT_EQ(j.dump(), write_pose_json(p, rig).dump());  // deterministic
}

TEST(PoseJson, RealRigsUseStructuralNames) {
  const rig::Rig fig = testing::shared_rig("RiggedFigure.glb");
  ASSERT_EQ(fig.joints.size(), 19u);
  const rig::Pose p = parse_pose_json(
      R"({"joints": [{"joint": "joint_7", "frame": "world", "axis": [0,0,1], "degrees": -60}]})", fig);
  EXPECT_EQ(p.rotations.at(0).joint, 7);
}

}  // namespace
}  // namespace sketchlift::api
