// libFuzzer target: the model reader. Accepted models must save and load back to the same text
// and tessellate to finite coordinates.
#include <cmath>

#include "fuzz_common.h"
#include "human/tessellate.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace human;
  HUMAN_FUZZ_EXPECTED({
    const Body b = parseBody(fuzz::text(data, size), "fuzz.json");
    const std::string saved = formatBody(b);
    if (formatBody(parseBody(saved, "saved.json")) != saved) fuzz::broken("save/load differs");
    int rings = 0;
    for (const Segment& s : b.segments()) rings += static_cast<int>(s.rings.size());
    if (rings <= 200) {  // keep each run short
      Tessellator t(3);
      for (const auto& p : t.build(b).positions) {
        if (!p.allFinite()) fuzz::broken("an accepted model gave a non-finite vertex");
      }
    }
  });
  return 0;
}
