// bench/shared_rigs.h — the rigs of tests/data/rigs for the benchmarks.
#pragma once
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "api/gltf_reader.h"

namespace sketchlift::bench {

/// Reads tests/data/rigs/<file>; throws when the file is missing.
inline rig::Rig shared_rig(const std::string& file) {
  const std::string path = std::string(SKETCHLIFT_SHARED_DATA) + "/rigs/" + file;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return api::read_rig_glb(s.str(), api::Limits{});
}

}  // namespace sketchlift::bench
