// tests/fuzz/fuzz_common.h — what every fuzz entry point shares: the contract under test.
// A parser may refuse bytes only with a typed sketchlift::Error (the server maps it to a 4xx);
// any other exception escapes LLVMFuzzerTestOneInput and aborts, so libFuzzer (or the corpus
// replay driver) reports it as a crash, as it does every sanitizer report.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "api/request_context.h"
#include "core/errors.h"

namespace sketchlift::fuzz {

/// The bytes as a view.
inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Limits small enough that a fuzzer input cannot make a legal but slow parse (the server's
/// defaults allow a million points); every check still runs, just at a lower count.
inline api::Limits fuzz_limits() {
  api::Limits l;
  l.max_points = 20'000;
  l.max_curves = 500;
  l.max_cycles = 500;
  l.max_strokes = 500;
  l.max_joints = 200;
  l.max_triangles = 50'000;
  l.max_svg_elements = 5'000;
  return l;
}

/// Runs `parse`; a typed refusal is an accepted outcome, anything else propagates.
template <class Parse>
void expect_typed_errors_only(Parse&& parse) {
  try {
    parse();
  } catch (const Error&) {
  }
}

}  // namespace sketchlift::fuzz
