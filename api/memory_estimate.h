// api/memory_estimate.h — a request's peak memory, estimated from what it asks for before
// anything is solved, so that a request the machine cannot hold is refused with 413 instead
// of being killed by the out-of-memory killer mid-solve. docs/design/memory.md has the model
// and its calibration against measured peak RSS (bench/peak_rss_bench).
#pragma once
#include <cstddef>
#include <string>

#include "api/canvas_request.h"
#include "api/curves_request.h"
#include "api/gltf_reader.h"
#include "api/pose_from_gesture_endpoint.h"
#include "api/request_context.h"

namespace sketchlift::api {

/// The estimated peak working set of one request's solve and encoded answer, in bytes over
/// the idle process (the body and its parse are not counted: --body-limit bounds them), and
/// the request field that drives it.
struct MemoryEstimate {
  double bytes = 0;
  std::string pointer;  ///< the JSON pointer a client changes to need less ("/options/edge_length")
  std::string driver;   ///< what the estimate counts, for the 413 message ("about 1.2e6 quads, glb")
};

/// Peak bytes of a quadrangulation and its answer in `format` (thesis chapter 3). The quad
/// count comes from the curve lengths and edge_length: every listed cycle of perimeter P holds
/// at most the quads of a disc, P^2 / (4 pi h^2) (isoperimetric bound, exact up to 4/pi for
/// a square patch); when cycles are to be found, the curves' junction graph gives the number
/// of faces F (E - V + components) and each curve borders at most two faces. Each quad costs
/// a calibrated number of bytes per output format. O(points).
MemoryEstimate estimate_quadrangulate_memory(const CurvesRequest& request, OutputFormat format);

/// Peak bytes of a build-canvas solve (thesis chapter 4): trajectories (rings) from the bone
/// lengths and the trajectory spacing of thesis 4.6, times ring_vertices, is the surfacing QP's
/// variable count, whose sparse interior-point factorisation dominates. O(joints + points).
MemoryEstimate estimate_canvas_memory(const CanvasRequest& request, OutputFormat format);

/// Peak bytes of a pose-from-gesture solve (thesis chapter 5): the rig's skinned meshes (read,
/// posed and re-encoded for glb/gltf answers) and per joint the embedding's label tables.
/// O(joints + meshes).
MemoryEstimate estimate_pose_memory(const PoseRequest& request, const GltfRigNodes& rig,
                                    OutputFormat format);

/// Throws TooLarge at estimate.pointer when estimate.bytes exceeds `max_bytes` (0: no limit).
void check_request_memory(const MemoryEstimate& estimate, std::size_t max_bytes);

}  // namespace sketchlift::api
