#include "human/widgets/view.h"

#include <algorithm>
#include <cctype>

namespace human::widgets {

const char* viewLabel(View view) {
  switch (view) {
    case View::Front:
      return "FRONT";
    case View::Side:
      return "SIDE";
    case View::Top:
      return "TOP";
    case View::Global:
      return "GLOBAL";
  }
  return "?";
}

std::optional<View> parseView(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "front") return View::Front;
  if (n == "side") return View::Side;
  if (n == "top") return View::Top;
  if (n == "global" || n == "perspective") return View::Global;
  return std::nullopt;
}

}  // namespace human::widgets
