// Hand-written pose files (api/pose_json.h: `sketchlift render-contours --pose`), read against
// a fixed three-joint chain, then applied (core/rig/pose.h): a pose the reader accepts must
// pose the rig to finite joint positions.
#include <cmath>
#include <cstdlib>

#include "api/pose_json.h"
#include "core/rig/pose.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

/// hips (root) -> spine -> head, one unit apart along +Y; "joint_3" a second root.
sketchlift::rig::Rig chain_rig() {
  sketchlift::rig::Rig rig;
  const char* names[] = {"hips", "spine", "head", "joint_3"};
  const int parents[] = {-1, 0, 1, -1};
  for (int i = 0; i < 4; ++i) {
    sketchlift::rig::Joint j;
    j.name = names[i];
    j.parent = parents[i];
    j.rest.translation = i == 0 || i == 3 ? sketchlift::Vec3(i, 0, 0) : sketchlift::Vec3(0, 1, 0);
    rig.joints.push_back(j);
    rig.inverse_bind.push_back(Eigen::Matrix4d::Identity());
  }
  return rig;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  static const rig::Rig rig = chain_rig();
  fuzz::expect_typed_errors_only([&] {
    const rig::Pose pose = api::parse_pose_json(fuzz::bytes(data, size), rig);
    const rig::PosedRig posed = rig::apply_pose(rig, pose);
    for (const Vec3& p : posed.joint_positions)
      if (!p.allFinite()) std::abort();  // an accepted pose must stay finite
  });
  return 0;
}
