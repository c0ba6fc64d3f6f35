// The `sketchlift` binary: one subcommand per file, registered here.
#include <CLI/CLI.hpp>

#include "server/commands.h"
#include "server/render_contours_command.h"

int main(int argc, char** argv) {
  CLI::App app{"sketchlift: sketches to 3D (quad meshes of curve networks, character canvases, "
               "gesture posing)"};
  app.require_subcommand(1);
  sketchlift::server::add_serve_command(app);
  sketchlift::server::add_quadrangulate_command(app);
  sketchlift::server::add_render_contours_command(app);
  sketchlift::server::add_pose_command(app);
  sketchlift::server::add_build_canvas_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
