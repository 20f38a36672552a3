// Shared by the libFuzzer targets: a small body to apply inputs to, and the rule that only the
// readers' own errors may come out of them.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "human/body.h"
#include "human/io.h"
#include "test_models.h"

namespace human::fuzz {

/// Three segments seg0 -> seg1 -> seg2 of 4 rings of 6 points, closed at both ends.
inline const Body& smallBody() {
  static const Body b = models::bentChain(3, 4, 6, 20);
  return b;
}

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A property the readers promise broke: stop, so that libFuzzer keeps the input.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

}  // namespace human::fuzz

/// Runs `f`; ParseError and ModelError are the readers' answers to bad input, anything else
/// escapes (and libFuzzer reports it).
#define HUMAN_FUZZ_EXPECTED(f)         \
  try {                                \
    f;                                 \
  } catch (const human::ParseError&) { \
  } catch (const human::ModelError&) { \
  }
