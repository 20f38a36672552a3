// The four views of the thesis's screen (figure 3-3), named without any VTK type.
#pragma once

#include <optional>
#include <string>

namespace human::widgets {

/// Front, side and top are orthographic; Global is the perspective view.
enum class View { Front, Side, Top, Global };

/// The label drawn in the viewport: "FRONT", "SIDE", "TOP", "GLOBAL".
const char* viewLabel(View view);
/// Parses "front", "side", "top", "global" or "perspective" (any case).
std::optional<View> parseView(const std::string& name);

}  // namespace human::widgets
