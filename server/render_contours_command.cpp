// `sketchlift render-contours RIG.glb [--pose POSE.json] [--view yaw,pitch,roll] [--height PX]`
#include "server/render_contours_command.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "api/contour_render.h"
#include "api/gltf_reader.h"
#include "api/pose_json.h"
#include "core/errors.h"
#include "server/batch.h"

namespace sketchlift::server {
namespace {

struct RenderContoursJob {
  std::string rig;
  std::string pose;
  std::vector<double> view = {0.0, 0.0, 0.0};
  double height = 512.0;
  double margin = 0.05;
  int smooth = 0;
  double min_length = 2.0;
  std::string output;
  std::string skeleton;
};

int run(const RenderContoursJob& job) {
  try {
    const rig::Rig rig = api::read_rig_glb(read_file(job.rig), api::Limits{});
    const rig::Pose pose =
        job.pose.empty() ? rig::Pose{} : api::parse_pose_json(read_file(job.pose), rig);
    contour::CharacterDrawingOptions options;
    options.view = {job.view[0], job.view[1], job.view[2]};
    options.fit.height_px = job.height;
    options.fit.margin = job.margin;
    options.contours.chains.smoothing_iterations = job.smooth;
    options.contours.chains.min_length = job.min_length;
    const api::ContourRender r = api::render_contours(rig, pose, options);
    std::filesystem::path svg = job.output.empty()
                                    ? std::filesystem::path(std::filesystem::path(job.rig).stem().string() + ".svg")
                                    : std::filesystem::path(job.output);
    std::filesystem::path json = job.skeleton.empty()
                                     ? std::filesystem::path(svg).replace_extension(".json")
                                     : std::filesystem::path(job.skeleton);
    write_file(svg, r.svg);
    write_file(json, r.json.dump(2) + "\n");
    std::cerr << "wrote " << svg.string() << " and " << json.string() << "\n";
    return 0;
  } catch (...) {
    return report_command_failure("render-contours", std::current_exception());
  }
}

}  // namespace

void add_render_contours_command(CLI::App& app) {
  auto* c = app.add_subcommand(
      "render-contours",
      "draw a rigged glTF character's visible occluding contours (SVG) and its posed joints "
      "in the drawing frame (JSON, build-canvas skeleton format)");
  auto job = std::make_shared<RenderContoursJob>();
  c->add_option("rig", job->rig, "rigged, skinned character (.glb)")->required();
  c->add_option("--pose", job->pose, "pose file (JSON, see docs/design/ground_truth.md)");
  c->add_option("--view", job->view,
                "yaw,pitch,roll in degrees (0,0,0 = front view of a +Z-facing glTF model)")
      ->delimiter(',')
      ->expected(3);
  c->add_option("--height", job->height, "page height in SVG units; the posed character "
                                         "fills it minus the margins")
      ->capture_default_str();
  c->add_option("--margin", job->margin, "margin on every side, fraction of the height")
      ->capture_default_str();
  c->add_option("--smooth", job->smooth, "Laplacian smoothing passes on the contours")
      ->capture_default_str();
  c->add_option("--min-length", job->min_length, "drop contour pieces shorter than this")
      ->capture_default_str();
  c->add_option("-o,--output", job->output, "SVG path (default: <rig stem>.svg)");
  c->add_option("--skeleton", job->skeleton, "JSON path (default: the SVG path with .json)");
  c->callback([job] {
    const int code = run(*job);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace sketchlift::server
