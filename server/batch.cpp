#include "server/batch.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "server/problem.h"

namespace sketchlift::server {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool any_directory(const BatchJob& job) {
  return std::any_of(job.inputs.begin(), job.inputs.end(),
                     [](const std::string& in) { return fs::is_directory(in); });
}

/// A whole decimal number, or nullopt.
std::optional<std::size_t> parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  const auto index = parse_count(text.substr(0, slash));
  const auto count = slash == std::string_view::npos ? std::nullopt
                                                     : parse_count(text.substr(slash + 1));
  if (!index || !count) {
    throw std::runtime_error("shard \"" + std::string(text) +
                             "\" is not i/n (two whole numbers, e.g. 0/4)");
  }
  if (*count == 0 || *index >= *count) {
    throw std::runtime_error("shard \"" + std::string(text) + "\" needs 0 <= i < n");
  }
  return {*index, *count};
}

Shard resolve_shard(const std::string& flag) {
  if (!flag.empty()) return parse_shard(flag);
  const char* index = std::getenv("JOB_COMPLETION_INDEX");
  const char* count = std::getenv("JOB_COMPLETIONS");
  if (!index || !count) return {};
  try {
    return parse_shard(std::string(index) + "/" + count);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("JOB_COMPLETION_INDEX/JOB_COMPLETIONS: ") + e.what());
  }
}

void add_batch_options(CLI::App& command, BatchJob& job) {
  command.add_option("inputs", job.inputs, "input files or directories")->required();
  command.add_option("-o,--output", job.output,
                     "output file (one input) or directory (several inputs)")
      ->required();
  command.add_option("--format", job.format, "output format")
      ->check(CLI::IsMember({"json", "obj", "glb", "gltf"}))
      ->capture_default_str();
  command.add_option("--deadline", job.deadline_seconds,
                     "compute deadline per input in seconds (options.max_seconds may lower it)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--shard", job.shard,
                     "run shard i/n only: the inputs at positions k with k % n == i "
                     "(default: JOB_COMPLETION_INDEX/JOB_COMPLETIONS when set, else all)");
}

std::vector<BatchInput> collect_inputs(const BatchJob& job) {
  std::vector<BatchInput> out;
  const auto accept = [&](const fs::path& path, bool from_directory) {
    const auto type = job.input_types.find(lower_extension(path));
    if (type == job.input_types.end()) {
      if (from_directory) return;
      std::string known;
      for (const auto& [ext, media] : job.input_types) known += (known.empty() ? "" : ", ") + ext;
      throw std::runtime_error(path.string() + ": unsupported file type (accepted: " + known + ")");
    }
    out.push_back({path, type->second});
  };
  for (const auto& in : job.inputs) {
    const fs::path path(in);
    if (fs::is_directory(path)) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(path))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) accept(f, true);
    } else if (fs::is_regular_file(path)) {
      accept(path, false);
    } else {
      throw std::runtime_error(in + ": no such file or directory");
    }
  }
  if (out.empty()) throw std::runtime_error("no input files found");
  return out;
}

std::vector<fs::path> output_paths(const std::vector<BatchInput>& inputs, const BatchJob& job) {
  if (inputs.size() == 1 && !any_directory(job)) return {fs::path(job.output)};
  std::map<std::string, int> stems;
  for (const auto& in : inputs) ++stems[in.path.stem().string()];
  std::vector<fs::path> out;
  std::set<fs::path> seen;
  for (const auto& in : inputs) {
    const std::string base = stems[in.path.stem().string()] > 1 ? in.path.filename().string()
                                                                 : in.path.stem().string();
    fs::path path = fs::path(job.output) / (base + "." + job.format);
    if (!seen.insert(path).second)
      throw std::runtime_error("two inputs would both be written to " + path.string() +
                               "; rename one");
    out.push_back(std::move(path));
  }
  return out;
}

int run_batch(const BatchJob& job, const Endpoint& endpoint, std::ostream& progress) {
  std::vector<BatchInput> inputs;
  std::vector<fs::path> outputs;
  api::RequestContext context;
  try {
    const Shard shard = resolve_shard(job.shard);
    const std::vector<BatchInput> all = collect_inputs(job);
    const std::vector<fs::path> all_outputs = output_paths(all, job);
    for (std::size_t k = shard.index; k < all.size(); k += shard.count) {
      inputs.push_back(all[k]);
      outputs.push_back(all_outputs[k]);
    }
    if (shard.count > 1) {
      progress << "shard " << shard.index << '/' << shard.count << ": " << inputs.size() << " of "
               << all.size() << " inputs\n";
    }
    context.format = api::negotiate_format(job.format, "");
  } catch (const std::exception& e) {
    progress << "error: " << e.what() << '\n';
    return 2;
  }
  context.default_max_seconds = job.deadline_seconds;
  context.max_seconds_cap = std::max(job.deadline_seconds, context.max_seconds_cap);

  std::vector<std::string> failed;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& in = inputs[i];
    const auto start = std::chrono::steady_clock::now();
    std::string outcome;
    try {
      const std::string body = read_file(in.path);
      const api::Encoded answer = endpoint(body, in.content_type, context);
      if (outputs[i].has_parent_path()) fs::create_directories(outputs[i].parent_path());
      write_file(outputs[i], answer.body);
      outcome = "ok";
    } catch (...) {
      const auto error = std::current_exception();
      const Problem p = problem_from_exception(error);
      std::ostringstream why;
      why << p.status << ' ' << p.kind << ": "
          << (p.internal ? describe_exception(error) : p.detail);
      for (const auto& loc : p.errors)
        if (!loc.pointer.empty() && loc.message != p.detail)
          why << " [" << loc.pointer << ": " << loc.message << ']';
      outcome = "failed " + why.str();
      failed.push_back(in.path.string() + ": " + why.str());
    }
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::steady_clock::now() - start)
                        .count();
    progress << '[' << i + 1 << '/' << inputs.size() << "] " << in.path.filename().string() << ' '
             << outcome << ' ' << ms << " ms\n";
  }
  if (failed.empty()) return 0;
  progress << failed.size() << " of " << inputs.size() << " inputs failed:\n";
  for (const auto& f : failed) progress << "  " << f << '\n';
  return 1;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_file(const std::filesystem::path& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int report_command_failure(std::string_view command, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    std::cerr << command << ": " << e.kind() << ": " << e.what();
    for (const auto& w : e.where())
      if (!w.pointer.empty()) std::cerr << " (at " << w.pointer << ")";
    std::cerr << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << command << ": " << e.what() << "\n";
  } catch (...) {
    std::cerr << command << ": unknown failure\n";
  }
  return 2;
}

}  // namespace sketchlift::server
