// libFuzzer target: the BVH reader. Accepted files must write back to the same values and give
// finite joint positions.
#include "fuzz_common.h"
#include "human/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace human;
  HUMAN_FUZZ_EXPECTED({
    const Bvh b = parseBvh(fuzz::text(data, size), "fuzz.bvh");
    const Bvh again = parseBvh(formatBvh(b), "again.bvh");
    if (again.motion != b.motion || again.joints.size() != b.joints.size()) {
      fuzz::broken("write/read of a BVH differs");
    }
    for (int f = -1; f < std::min(b.frames, 3); ++f) {
      for (const auto& t : b.pose(f)) {
        if (!t.translation().allFinite()) fuzz::broken("a non-finite joint position");
      }
    }
  });
  return 0;
}
