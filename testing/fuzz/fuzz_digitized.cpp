// libFuzzer target: the digitized-description reader and applyDigitized (all or nothing).
#include "fuzz_common.h"
#include "human/digitized.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace human;
  Body b = fuzz::smallBody();
  const std::string before = formatBody(b);
  bool applied = false;
  HUMAN_FUZZ_EXPECTED({
    applyDigitized(b, parseDigitized(fuzz::text(data, size), "fuzz.dig"), "fuzz.dig");
    applied = true;
    b.validate();
    const std::string text = formatDigitized(b);
    if (formatDigitized(b) != text) fuzz::broken("formatDigitized is not deterministic");
  });
  if (!applied && formatBody(b) != before) fuzz::broken("a refused description changed the body");
  return 0;
}
