// libFuzzer target: the posture reader and applyPosture (all or nothing).
#include "fuzz_common.h"
#include "human/posture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace human;
  Body b = fuzz::smallBody();
  const std::string before = formatBody(b);
  bool applied = false;
  HUMAN_FUZZ_EXPECTED({
    const Posture p = parsePosture(fuzz::text(data, size), "fuzz.json");
    const std::string saved = formatPosture(p);
    if (formatPosture(parsePosture(saved, "saved.json")) != saved) {
      fuzz::broken("save/load of a posture differs");
    }
    applyPosture(b, p);
    applied = true;
  });
  if (!applied && formatBody(b) != before) fuzz::broken("a refused posture changed the body");
  for (const auto& w : b.worldTransforms()) {
    if (!w.matrix().allFinite()) fuzz::broken("a posture gave a non-finite transform");
  }
  return 0;
}
