// `sketchlift pose RIG.glb DRAWING.svg -o OUT [--format json|glb|gltf] [--scale S]`
// POST /v1/pose-from-gesture over files: the same api/ function as the server.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "api/gltf_writer.h"
#include "api/pose_from_gesture_endpoint.h"
#include "core/errors.h"
#include "server/batch.h"
#include "server/commands.h"

namespace sketchlift::server {
namespace {

struct PoseJob {
  std::string rig;
  std::string drawing;
  std::string output;
  std::string format = "json";
  double scale = 0.0;
  int candidates = 1;
  double deadline_seconds = 300;
  bool diagnostics = false;
};

int run(const PoseJob& job) {
  try {
    nlohmann::json body;
    const std::string rig = read_file(job.rig);
    if (!rig.empty() && rig.front() == '{') body["rig"]["gltf"] = nlohmann::json::parse(rig);
    else body["rig"]["glb_base64"] = api::base64_encode(rig);
    body["drawing"]["svg"] = read_file(job.drawing);
    if (job.scale > 0) body["camera"]["scale"] = job.scale;
    body["options"]["candidates"] = job.candidates;
    api::RequestContext context;
    context.format = api::negotiate_format(job.format, "");
    context.diagnostics_svg = job.diagnostics;
    context.default_max_seconds = job.deadline_seconds;
    context.max_seconds_cap = job.deadline_seconds;
    const api::Encoded out = api::pose_from_gesture_endpoint(body.dump(), "application/json", context);
    write_file(job.output, out.body);
    std::cerr << "wrote " << job.output << " (" << out.content_type << ")\n";
    return 0;
  } catch (...) {
    return report_command_failure("pose", std::current_exception());
  }
}

}  // namespace

void add_pose_command(CLI::App& app) {
  auto* c = app.add_subcommand(
      "pose", "pose a rigged glTF character (bind pose) from a gesture drawing (SVG)");
  auto job = std::make_shared<PoseJob>();
  c->add_option("rig", job->rig, "rigged, skinned character in its bind pose (.glb or .gltf)")
      ->required();
  c->add_option("drawing", job->drawing, "gesture drawing (.svg)")->required();
  c->add_option("-o,--output", job->output, "output file")->required();
  c->add_option("--format", job->format, "json, glb or gltf")
      ->check(CLI::IsMember({"json", "glb", "gltf"}))
      ->capture_default_str();
  c->add_option("--scale", job->scale, "drawing units per model unit (default: estimated)");
  c->add_option("--candidates", job->candidates, "distinct poses to return (JSON)")
      ->capture_default_str();
  c->add_option("--deadline", job->deadline_seconds, "compute deadline in seconds")
      ->capture_default_str();
  c->add_flag("--diagnostics", job->diagnostics, "add the embedding SVG to the JSON answer");
  c->callback([job] {
    const int code = run(*job);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace sketchlift::server
