// server/commands.h — the subcommands of the `sketchlift` binary. Each lives in its own
// file (server/<name>_command.cpp) and is registered by one line in server/main.cpp.
#pragma once

namespace CLI {
class App;
}

namespace sketchlift::server {

/// `sketchlift serve [flags]`: the HTTP server (server/serve_command.cpp).
void add_serve_command(CLI::App& app);
/// `sketchlift quadrangulate IN... -o OUT`: POST /v1/quadrangulate over files
/// (server/quadrangulate_command.cpp).
void add_quadrangulate_command(CLI::App& app);
/// `sketchlift pose RIG DRAWING -o OUT`: POST /v1/pose-from-gesture over files (server/pose_command.cpp).
void add_pose_command(CLI::App& app);
/// `sketchlift build-canvas DRAWING SKELETON -o OUT`: POST /v1/build-canvas over files
/// (server/build_canvas_command.cpp).
void add_build_canvas_command(CLI::App& app);

}  // namespace sketchlift::server
