// server/batch.h — "read inputs, run an endpoint, write outputs": the body of every file
// subcommand (`sketchlift quadrangulate`, and later render-contours, build-canvas, ...).
#pragma once
#include <exception>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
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

/// One shard of a batch: of the collected inputs (in collect_inputs order), those whose
/// 0-based position k has k % count == index. Ours: round-robin rather than blocks, so
/// that inputs sorted by name, which often cluster by size, spread evenly over the shards.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

/// Parses "i/n" with 0 <= i < n. Throws std::runtime_error naming the problem.
Shard parse_shard(std::string_view text);

/// The shard to run: `flag` when given; else, as in a Kubernetes indexed Job, the
/// JOB_COMPLETION_INDEX-th of JOB_COMPLETIONS when both are set; else all inputs (0/1).
/// Throws std::runtime_error when the flag or the variables are malformed.
Shard resolve_shard(const std::string& flag);

/// What a file subcommand was asked to do.
struct BatchJob {
  std::vector<std::string> inputs;   ///< files or directories
  std::string output;                ///< a file (one input) or a directory (several)
  std::string format = "json";       ///< json, obj, glb or gltf
  double deadline_seconds = 300;     ///< compute deadline per input
  std::string shard;                 ///< --shard "i/n" (empty: resolve_shard's defaults)
  /// Accepted extensions (lowercase, with the dot) and their media types.
  std::map<std::string, std::string> input_types;
};

/// Adds the shared flags to `command`: positional IN..., -o/--output, --format, --deadline,
/// --shard.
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

/// Runs `endpoint` on every input of the job's shard through the same api/ code as the
/// server, writes each answer, and prints one progress line per input to `progress`
/// ("[3/12] boat.obj ok 120 ms", or "... failed 422 invalid-input: <detail>"; numbered
/// within the shard, after a "shard i/n: m of N inputs" line when there are several shards).
/// Output paths are those of the whole batch, so every shard names its files alike.
/// Returns the process exit code: 0 when all succeeded (also for an empty shard), 1 when
/// any failed, 2 when the inputs, outputs or shard could not be set up.
int run_batch(const BatchJob& job, const Endpoint& endpoint, std::ostream& progress);

/// The whole file at `path`; throws std::runtime_error "cannot read <path>".
std::string read_file(const std::filesystem::path& path);
/// Writes `data` to `path` (replacing it); throws std::runtime_error "cannot write <path>".
void write_file(const std::filesystem::path& path, const std::string& data);

/// Prints "<command>: <kind>: <message> (at <pointer>)" on stderr for a one-shot command
/// that failed with `error`, and returns its exit code: 1 for a sketchlift::Error (bad
/// input, no solution, deadline), 2 for anything else.
int report_command_failure(std::string_view command, std::exception_ptr error);

}  // namespace sketchlift::server
