// `sketchlift build-canvas DRAWING.svg SKELETON.json -o OUT [--format json|obj|glb|gltf]`:
// POST /v1/build-canvas over files. SKELETON.json is what `sketchlift render-contours`
// writes (its "joints" are the skeleton; its other members are ignored), or a bare
// {"joints": [...]}; DRAWING may also be a strokes JSON ({"strokes": [...]}).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "api/build_canvas_endpoint.h"
#include "core/errors.h"
#include "server/batch.h"
#include "server/commands.h"

namespace sketchlift::server {
namespace {

struct BuildCanvasJob {
  std::string drawing;
  std::string skeleton;
  std::string output;
  std::string format = "json";
  double deadline_seconds = 300;
  int ring_vertices = 30;
  bool diagnostics = false;
};

/// The request body of the two files (docs/design/canvas.md "CLI").
std::string request_body(const BuildCanvasJob& job) {
  nlohmann::json body;
  const std::string drawing = read_file(job.drawing);
  if (std::filesystem::path(job.drawing).extension() == ".json")
    body["drawing"] = nlohmann::json::parse(drawing);
  else
    body["drawing"]["svg"] = drawing;
  const nlohmann::json skeleton = nlohmann::json::parse(read_file(job.skeleton));
  if (!skeleton.is_object() || !skeleton.contains("joints"))
    throw std::runtime_error(job.skeleton + " has no \"joints\" (expected the JSON of render-contours)");
  body["skeleton"]["joints"] = skeleton["joints"];
  body["options"]["ring_vertices"] = job.ring_vertices;
  return body.dump();
}

int run(const BuildCanvasJob& job) {
  try {
    api::RequestContext context;
    context.format = api::negotiate_format(job.format, "");
    context.diagnostics_svg = job.diagnostics;
    context.default_max_seconds = job.deadline_seconds;
    context.max_seconds_cap = job.deadline_seconds;
    const api::Encoded out = api::build_canvas_endpoint(request_body(job), "application/json", context);
    const std::string path = job.output.empty()
                                 ? std::filesystem::path(job.drawing).stem().string() + "_canvas." + job.format
                                 : job.output;
    write_file(path, out.body);
    std::cerr << "wrote " << path << "\n";
    return 0;
  } catch (...) {
    return report_command_failure("build-canvas", std::current_exception());
  }
}

}  // namespace

void add_build_canvas_command(CLI::App& app) {
  auto* c = app.add_subcommand(
      "build-canvas",
      "build a rigged 3D canvas from a contour drawing (SVG) and a skeleton posed over it "
      "(the JSON that render-contours writes)");
  auto job = std::make_shared<BuildCanvasJob>();
  c->add_option("drawing", job->drawing, "contour drawing (.svg, or .json with \"strokes\")")->required();
  c->add_option("skeleton", job->skeleton, "skeleton JSON ({\"joints\": [...]}, as render-contours writes)")
      ->required();
  c->add_option("-o,--output", job->output, "output file (default: <drawing stem>_canvas.<format>)");
  c->add_option("--format", job->format, "json, obj, glb or gltf")
      ->check(CLI::IsMember({"json", "obj", "glb", "gltf"}))
      ->capture_default_str();
  c->add_option("--deadline", job->deadline_seconds, "compute deadline in seconds")->capture_default_str();
  c->add_option("--ring-vertices", job->ring_vertices, "vertices per ring (8..240)")->capture_default_str();
  c->add_flag("--diagnostics", job->diagnostics, "JSON output: add the segmentation diagnostics SVG");
  c->callback([job] {
    const int code = run(*job);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace sketchlift::server
