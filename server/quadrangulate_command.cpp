// `sketchlift quadrangulate IN... -o OUT [--format json|obj|glb|gltf]`
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "api/quadrangulate_endpoint.h"
#include "server/batch.h"
#include "server/commands.h"

namespace sketchlift::server {

void add_quadrangulate_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "quadrangulate", "quad-mesh 3D curve networks (.json requests or .obj polylines)");
  auto job = std::make_shared<BatchJob>();
  job->input_types = {{".json", "application/json"}, {".obj", "model/obj"}};
  add_batch_options(*command, *job);
  command->callback([job] {
    const int code = run_batch(*job, api::quadrangulate_endpoint, std::cerr);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace sketchlift::server
