// api/build_canvas_endpoint.cpp
#include "api/build_canvas_endpoint.h"

#include <algorithm>
#include <chrono>

#include "api/canvas_diagnostics_svg.h"
#include "api/canvas_json.h"
#include "api/canvas_request.h"
#include "api/errors.h"
#include "api/gltf_writer.h"
#include "api/memory_estimate.h"
#include "api/obj_polylines.h"

namespace sketchlift::api {

Encoded build_canvas_endpoint(std::string_view body, std::string_view content_type,
                              const RequestContext& context) {
  check_canvas_media_type(content_type);
  CanvasRequest request = parse_canvas_request(body, context.limits);
  check_request_memory(estimate_canvas_memory(request, context.format),
                       context.limits.max_request_memory);
  const double seconds = context.deadline_seconds(request.max_seconds);
  const Deadline deadline(seconds, context.cancel);
  request.options.on_stage = context.on_stage;

  const auto start = std::chrono::steady_clock::now();
  const canvas::Canvas result = canvas::build_canvas(request.drawing, request.skeleton, request.options, deadline);
  const double solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (result.mesh.mesh.faces.size() > context.limits.max_output_faces)
    throw TooLarge("/options/ring_vertices", "the canvas would have " +
                                                 std::to_string(result.mesh.mesh.faces.size()) +
                                                 " faces; the limit is " +
                                                 std::to_string(context.limits.max_output_faces));
  Encoded out;
  out.content_type = std::string(media_type(context.format));
  switch (context.format) {
    case OutputFormat::json:
      out.body = canvas_response_json(
          result, request.skeleton, solve_ms,
          context.diagnostics_svg ? canvas_diagnostics_svg(request.drawing, request.skeleton, result) : "");
      break;
    case OutputFormat::obj:
      out.body = write_obj_mesh(result.mesh.mesh);
      break;
    case OutputFormat::glb:
    case OutputFormat::gltf: {
      GltfWriteOptions options;
      options.binary = context.format == OutputFormat::glb;
      options.from_drawing_frame = true;
      options.uv = result.mesh.uv;
      options.name = "canvas";
      const GltfSkinOutput skin = canvas_gltf_skin(result, request.skeleton);
      out.body = write_gltf_mesh(result.mesh.mesh, &skin, options);
      break;
    }
  }
  return out;
}

}  // namespace sketchlift::api
