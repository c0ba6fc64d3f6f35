// server/render_contours_command.h — `sketchlift render-contours` (ground-truth drawings).
#pragma once

namespace CLI {
class App;
}

namespace sketchlift::server {

/// `sketchlift render-contours RIG.glb [--pose POSE.json] [--view yaw,pitch,roll]
/// [--height PX] [-o OUT.svg] [--skeleton OUT.json]`: the contour drawing of the posed rig
/// (SVG) and its posed joints in the drawing frame (build-canvas skeleton + view + pose).
void add_render_contours_command(CLI::App& app);

}  // namespace sketchlift::server
