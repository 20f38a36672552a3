// The range of samples per patch edge that every surface builder accepts.
#pragma once

namespace human {

/// Samples per patch edge: at least the patch's two corners, at most what keeps a figure's
/// vertex indices and memory in bounds.
constexpr int kMinSamples = 2;
constexpr int kMaxSamples = 65;

}  // namespace human
