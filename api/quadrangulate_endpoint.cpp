#include "api/quadrangulate_endpoint.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "api/curves_request.h"
#include "api/errors.h"
#include "api/gltf_writer.h"
#include "api/memory_estimate.h"
#include "api/mesh_json.h"
#include "api/obj_polylines.h"
#include "api/quad_diagnostics_svg.h"
#include "core/quad/quadrangulate.h"

namespace sketchlift::api {
namespace {

using ojson = nlohmann::ordered_json;

std::string curve_name(const quad::CurveNetwork& network, const quad::CurveRef& ref) {
  const std::string& id = network.curves.at(ref.curve).id;
  return ref.reversed ? "-" + id : id;
}

/// The JSON response of API.md "POST /v1/quadrangulate". solve_ms is the only field that
/// varies between runs of the same request (docs/design/networks.md). `diagnostics_svg`
/// adds "diagnostics": {"svg": ...} (docs/design/quad_diagnostics.md).
std::string response_json(const quad::Quadrangulation& q, double solve_ms, bool diagnostics_svg) {
  ojson out;
  ojson patches = ojson::array();
  for (const quad::Patch& p : q.patches) {
    ojson patch;
    patch["cycle"] = p.cycle;
    patch["corners"] = p.corners;
    patch["grid"] = p.grid;
    patches.push_back(std::move(patch));
  }
  out["patches"] = std::move(patches);
  ojson cycles = ojson::array();
  for (const quad::CycleReport& c : q.cycles) {
    ojson cycle;
    ojson names = ojson::array();
    for (const quad::CurveRef& r : c.curves) names.push_back(curve_name(q.network, r));
    cycle["curves"] = std::move(names);
    cycle["segments"] = c.segments;
    cycle["pairs"] = c.pairs;
    cycle["patches"] = c.patches;
    cycle["irregular_vertices"] = c.irregular_vertices;
    cycle["matching_cost"] = number_json(c.matching_cost);
    if (!c.surfaced) {  // a found cycle left without patches (docs/design/networks.md)
      cycle["surfaced"] = false;
      cycle["reason"] = c.reason;
      cycle["problem"] = c.problem;
    }
    if (c.fallback_layout) cycle["fallback_layout"] = true;
    if (c.t_junctions > 0) cycle["t_junctions"] = c.t_junctions;
    cycles.push_back(std::move(cycle));
  }
  out["cycles"] = std::move(cycles);
  ojson t_junctions = ojson::array();  // where the mesh keeps T-junctions, and why
  for (const quad::TJunctionSide& t : q.t_junction_sides) {
    ojson side;
    side["cycle"] = t.cycle;
    side["patch"] = t.patch;
    side["side"] = t.side;
    ojson names = ojson::array();
    for (int cv : t.curves) names.push_back(q.network.curves.at(static_cast<std::size_t>(cv)).id);
    side["curves"] = std::move(names);
    side["intervals"] = t.intervals;
    side["vertices"] = t.vertices;
    side["reason"] = t.reason;
    side["problem"] = t.problem;
    t_junctions.push_back(std::move(side));
  }
  out["t_junctions"] = std::move(t_junctions);
  std::size_t quads = 0;
  for (const auto& f : q.mesh.faces) quads += f.size() == 4 ? 1 : 0;
  ojson stats;
  stats["cycles"] = q.cycles.size();
  stats["patches"] = q.patches.size();
  stats["quads"] = quads;
  stats["vertices"] = q.mesh.vertices.size();
  stats["irregular_vertices"] = q.irregular_vertices;
  stats["t_junctions"] = q.t_junctions;
  stats["watertight"] = q.watertight;
  if (q.unsurfaced_cycles > 0) stats["unsurfaced_cycles"] = q.unsurfaced_cycles;
  stats["solve_ms"] = number_json(std::round(solve_ms * 10) / 10);
  out["stats"] = std::move(stats);
  if (diagnostics_svg) out["diagnostics"]["svg"] = quad_diagnostics_svg(q);
  // The mesh goes first (API.md order) and is written as text (api/mesh_json.h).
  std::string text = "{\"mesh\":";
  append_mesh_json(text, q.mesh);
  text += ',';
  text += std::string_view(out.dump()).substr(1);
  return text;
}

}  // namespace

Encoded quadrangulate_endpoint(std::string_view body, std::string_view content_type,
                               const RequestContext& context) {
  CurvesRequest request = parse_curves_body(body, content_type, context.limits);
  check_request_memory(estimate_quadrangulate_memory(request, context.format),
                       context.limits.max_request_memory);
  const double seconds = context.deadline_seconds(request.max_seconds);
  const Deadline deadline(seconds, context.cancel);
  request.options.on_stage = context.on_stage;

  const auto start = std::chrono::steady_clock::now();
  const quad::Quadrangulation result = quad::quadrangulate(request.network, request.options, deadline);
  const double solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (result.mesh.faces.size() > context.limits.max_output_faces)
    throw TooLarge("/options/edge_length",
                   "the mesh would have " + std::to_string(result.mesh.faces.size()) +
                       " faces; the limit is " + std::to_string(context.limits.max_output_faces) +
                       " (raise edge_length)");

  Encoded out;
  out.content_type = std::string(media_type(context.format));
  switch (context.format) {
    case OutputFormat::json:
      out.body = response_json(result, solve_ms, context.diagnostics_svg);
      break;
    case OutputFormat::obj:
      out.body = write_obj_mesh(result.mesh);
      break;
    case OutputFormat::glb:
    case OutputFormat::gltf: {
      GltfWriteOptions options;
      options.binary = context.format == OutputFormat::glb;
      options.name = "quadrangulation";
      out.body = write_gltf_mesh(result.mesh, nullptr, options);
      break;
    }
  }
  return out;
}

}  // namespace sketchlift::api
