// server/batch.h — "read inputs, run an endpoint, write outputs": the body of every file
// subcommand (`sketchlift quadrangulate`, and later render-contours, build-canvas, ...).
#pragma once
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "api/request_context.h"
#include "server/endpoint.h"

namespace CLI {
class App;
}

namespace sketchlift::server {

/// One input file and the media type its extension stands for.
struct BatchInput {
  std::filesystem::path path;
  std::string content_type;
};

/// What a file subcommand was asked to do.
struct BatchJob {
  std::vector<std::string> inputs;   ///< files or directories
  std::string output;                ///< a file (one input) or a directory (several)
  std::string format = "json";       ///< json, obj, glb or gltf
  double deadline_seconds = 300;     ///< compute deadline per input
  /// Accepted extensions (lowercase, with the dot) and their media types.
  std::map<std::string, std::string> input_types;
};

/// Adds the shared flags to `command`: positional IN..., -o/--output, --format, --deadline.
void add_batch_options(CLI::App& command, BatchJob& job);

/// Expands job.inputs: files must have an accepted extension; a directory contributes its
/// accepted files (not recursive), sorted by name. Throws std::runtime_error naming a
/// missing path, an unaccepted extension or an empty result.
std::vector<BatchInput> collect_inputs(const BatchJob& job);

/// Output path of each input: `output` itself when there is one input file and no
/// directory was named; otherwise `output/<stem>.<format>` (`<file name>.<format>` for
/// inputs sharing a stem). Throws std::runtime_error if two outputs would collide.
std::vector<std::filesystem::path> output_paths(const std::vector<BatchInput>& inputs,
                                                const BatchJob& job);

/// Runs `endpoint` on every input through the same api/ code as the server, writes
/// each answer, and prints one progress line per input to `progress`
/// ("[3/12] boat.obj ok 120 ms", or "... failed 422 invalid-input: <detail>").
/// Returns the process exit code: 0 when all succeeded, 1 when any failed, 2 when the
/// inputs or outputs could not be set up.
int run_batch(const BatchJob& job, const Endpoint& endpoint, std::ostream& progress);

}  // namespace sketchlift::server
