#include "human/widgets/status_text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "human/units.h"

namespace human::widgets {
namespace {

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

}  // namespace

std::string describe(const human::Body& body, const Selection& s) {
  if (s.empty() || s.segment < 0 || s.segment >= body.size()) return "";
  std::string d = body.segment(s.segment).name;
  if (s.kind == Selection::Kind::Ring || s.kind == Selection::Kind::Point) {
    d += " ring " + std::to_string(s.ring);
  }
  if (s.kind == Selection::Kind::Point) d += " point " + std::to_string(s.point);
  if (s.kind == Selection::Kind::VerticalCurve) d += " vertical curve " + std::to_string(s.point);
  return d;
}

std::string slotStatus(const StatusInputs& in) {
  // A joint's standard is described in full ("right knee: standard 3 of 5, key rx 80"); only a
  // slot file's name needs to say whether it can be read.
  const std::string ext = ".json";
  const bool file = in.slotFile.size() >= ext.size() &&
                    in.slotFile.compare(in.slotFile.size() - ext.size(), ext.size(), ext) == 0;
  return "   slot " + std::to_string(in.slot) + "  " + in.slotFile +
         (!file             ? ""
          : in.slotReadable ? "  (readable)"
                            : "  (empty)");
}

std::string cameraStatus(const StatusInputs& in) {
  return "   " + in.viewLabel +
         (in.parallel ? fmt("  height %.3f m", in.viewHeight)
                      : fmt("  eye distance %.2f m", in.eyeDistance));
}

std::string selectionStatus(const StatusInputs& in) {
  const human::Body& body = in.body;
  const Selection& s = in.selection;
  if (s.segment < 0 || s.segment >= body.size()) return "";
  std::ostringstream o;
  const human::Segment& seg = body.segment(s.segment);
  if (s.kind == Selection::Kind::Segment || s.kind == Selection::Kind::VerticalCurve ||
      in.mode == Mode::MoveJoint) {
    o << fmt("   rx %.1f", degrees(seg.pose.x())) << fmt("  ry %.1f", degrees(seg.pose.y()))
      << fmt("  rz %.1f deg", degrees(seg.pose.z()))
      << fmt("  (joint angle %.1f)", 180 - degrees(std::abs(seg.pose.x())))
      << fmt("   length %.3f m", seg.length);
    if (seg.limits[0]) {
      o << fmt("   rx limits %.0f", degrees(seg.limits[0]->first))
        << fmt("..%.0f", degrees(seg.limits[0]->second));
    }
  } else if (s.ring >= 0 && s.ring < static_cast<int>(seg.rings.size())) {
    const human::Ring& r = seg.rings[s.ring];
    if (s.kind == Selection::Kind::Point && s.point >= 0 &&
        s.point < static_cast<int>(r.points.size())) {
      o << fmt("   x %.4f", r.points[s.point].x()) << fmt("  y %.4f m", r.points[s.point].y());
    }
    o << fmt("   tz %.4f m", r.tz) << fmt("  tilt %.1f", degrees(r.tilt))
      << fmt("  twist %.1f deg", degrees(r.twist)) << fmt("  sx %.3f", r.sx)
      << fmt("  sy %.3f", r.sy);
  }
  if (seg.mirrorOf >= 0) o << "   (mirror of " << body.segment(seg.mirrorOf).name << ")";
  return o.str();
}

std::string statusText(const StatusInputs& in) {
  const ModeInfo& m = modeInfo(in.mode);
  std::string o = m.name;
  if (in.menuOpen) o += " (menu)";
  const std::string what = describe(in.body, in.selection);
  if (!what.empty()) o += "   " + what;
  if (m.status) o += m.status(in);
  if (in.mirrorPosture) o += "   [mirror posture]";
  if (!in.message.empty()) o += "   -- " + in.message;
  return o;
}

std::string buttonHelp(Mode mode) {
  const ModeInfo& m = modeInfo(mode);
  if (mode == Mode::Pick) {
    return "PICK   left: pick and hold for the menu   middle: zoom in   right: zoom out   "
           "h: help";
  }
  if (mode == Mode::Help) return "HELP   release the button (or press h) to return to PICK";
  std::string s = std::string(m.name) + "   ";
  if (std::string(m.vertical) != "-") s += std::string("up/down: ") + m.vertical + "   ";
  if (std::string(m.horizontal) != "-") s += std::string("left/right: ") + m.horizontal + "   ";
  s += std::string("middle: ") + m.middle + "   right: " + m.right + "   release: PICK";
  return s;
}

std::string buttonStripText(Mode mode, bool menuOpen, bool fromKey) {
  std::string s = menuOpen ? "MENU   move to an item and hold the button to choose it   "
                             "release: back to PICK"
                           : buttonHelp(mode);
  if (fromKey && mode != Mode::Pick) {
    s += "   (from the keyboard: no button needed; click or Return ends, Escape cancels)";
  }
  return s;
}

}  // namespace human::widgets
