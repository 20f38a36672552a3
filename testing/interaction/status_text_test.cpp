// The modeller's strips, HELP screen, menus and tables as pure functions: no window, no X.
#include "human/widgets/status_text.h"

#include <gtest/gtest.h>

#include "human/io.h"
#include "human/widgets/commands.h"
#include "modeller_menu.h"

namespace hw = human::widgets;
using hw::Mode;
using K = hw::Selection::Kind;

namespace {

const human::Body& figure() {
  static const human::Body body = human::loadBody(std::string(HUMAN_DATA_DIR) + "/default.json");
  return body;
}

hw::Selection pick(K kind, const std::string& segment, int ring = -1, int point = -1) {
  hw::Selection s;
  s.kind = kind;
  s.segment = figure().find(segment);
  s.ring = ring;
  s.point = point;
  return s;
}

std::vector<std::string> labels(hw::Place place, bool picked,
                                hw::MenuStandards standards = hw::MenuStandards::None) {
  std::vector<std::string> out;
  for (const auto& item : hw::menuItems(place, picked, standards)) out.push_back(item.label);
  return out;
}

}  // namespace

TEST(StatusText, MoveJointShowsTheAnglesTheJointAngleAndTheLength) {
  hw::StatusInputs in(figure());
  in.mode = Mode::MoveJoint;
  in.selection = pick(K::Segment, "right_shank");
  const human::Segment& shank = figure().segment(in.selection.segment);
  char angles[128];
  std::snprintf(angles, sizeof angles, "   rx %.1f  ry %.1f  rz %.1f deg  (joint angle %.1f)",
                shank.pose.x() * 180 / M_PI, shank.pose.y() * 180 / M_PI,
                shank.pose.z() * 180 / M_PI, 180 - std::abs(shank.pose.x()) * 180 / M_PI);
  const std::string text = hw::statusText(in);
  EXPECT_EQ(text.rfind("MOVE JOINT   right_shank" + std::string(angles), 0), 0u) << text;
  EXPECT_NE(text.find("length "), std::string::npos) << text;
}

TEST(StatusText, APickedPointShowsItsCoordinatesAndItsRing) {
  hw::StatusInputs in(figure());
  in.selection = pick(K::Point, "right_thigh", 1, 2);
  const std::string text = hw::statusText(in);
  EXPECT_EQ(text.rfind("PICK   right_thigh ring 1 point 2   x ", 0), 0u) << text;
  EXPECT_NE(text.find("  sx "), std::string::npos) << text;
  EXPECT_EQ(text.find("rx "), std::string::npos) << "no joint angles for a point: " << text;
}

TEST(StatusText, TheIOModesShowTheSlotAndTheViewingModesTheCamera) {
  hw::StatusInputs in(figure());
  in.mode = Mode::PostureIO;
  in.slot = 3;
  in.slotFile = "posture-3.json";
  in.slotReadable = true;
  EXPECT_EQ(hw::statusText(in), "POSTURE I/O   slot 3  posture-3.json  (readable)");
  in.mode = Mode::ShapeIO;
  in.slotFile = "right knee: standard 4 of 5, key rx 120";
  EXPECT_EQ(hw::statusText(in), "SHAPE I/O   slot 3  right knee: standard 4 of 5, key rx 120")
      << "a standard is described in full, without (readable)";
  in.mode = Mode::ChangeView;
  in.viewLabel = "FRONT";
  in.viewHeight = 2;
  EXPECT_EQ(hw::statusText(in), "CHANGE VIEW   FRONT  height 2.000 m");
  in.parallel = false;
  in.viewLabel = "GLOBAL";
  in.eyeDistance = 4.5;
  in.mirrorPosture = true;
  in.message = "undone";
  in.menuOpen = true;
  EXPECT_EQ(hw::statusText(in),
            "CHANGE VIEW (menu)   GLOBAL  eye distance 4.50 m   [mirror posture]   -- undone");
}

TEST(StatusText, TheButtonStripFollowsTheMenuAndTheKeyboard) {
  EXPECT_EQ(hw::buttonStripText(Mode::Pick, false, false), hw::buttonHelp(Mode::Pick));
  EXPECT_EQ(hw::buttonStripText(Mode::Pick, true, false).rfind("MENU   ", 0), 0u);
  const std::string key = hw::buttonStripText(Mode::MoveRing, false, true);
  EXPECT_EQ(key.rfind("MOVE RING   up/down: tz along segment   left/right: tilt   ", 0), 0u) << key;
  EXPECT_NE(key.find("(from the keyboard"), std::string::npos) << key;
  EXPECT_EQ(hw::buttonHelp(Mode::PostureIO),
            "POSTURE I/O   left/right: choose the slot   middle: load   right: save   release: "
            "PICK");
}

TEST(HelpText, ListsEveryModeWithItsPlaceAndEveryCommandWithItsKeys) {
  hw::KeyBindings keys = hw::KeyBindings::defaults();
  keys.bind("u", "edit.undo");
  const std::string text = hw::helpScreenText(keys);
  for (const hw::ModeInfo& m : hw::modeTable()) {
    EXPECT_NE(text.find(m.name), std::string::npos) << m.name;
  }
  EXPECT_NE(text.find("move ring (point, ring)"), std::string::npos);
  EXPECT_NE(text.find("(release the button)"), std::string::npos);
  EXPECT_NE(text.find("ctrl+z,u"), std::string::npos) << "a user's key shows beside the default";
  for (const hw::CommandInfo& c : hw::commandTable()) {
    bool entersMode = false;
    for (const hw::ModeInfo& m : hw::modeTable()) {
      entersMode |= m.mode != Mode::Pick && std::string(c.name) == m.command;
    }
    if (entersMode) continue;
    EXPECT_NE(text.find(c.description), std::string::npos) << c.name;
  }
  EXPECT_EQ(text.find("CHANGE VIEW on the view"), std::string::npos)
      << "the modes' commands are in the mode table, not again in the key list";
}

TEST(ModeTable, EveryModeButPickHasACommandAndTheDefaultsBindItsKeys) {
  const hw::KeyBindings keys = hw::KeyBindings::defaults();
  for (const hw::ModeInfo& m : hw::modeTable()) {
    EXPECT_TRUE(hw::isCommand(m.command)) << m.name;
    for (const char* k : m.keys) EXPECT_EQ(keys.command(k), m.command) << k;
    EXPECT_EQ(m.mode == Mode::Pick, m.places.empty()) << m.name;
  }
  EXPECT_EQ(hw::placeText(hw::modeInfo(Mode::MoveJoint)), "segment");
  EXPECT_EQ(hw::placeText(hw::modeInfo(Mode::ChangeRing)), "point, ring");
  EXPECT_EQ(hw::placeText(hw::modeInfo(Mode::Help)), "border");
  EXPECT_EQ(hw::findCommand("no.such"), nullptr);
}

TEST(ModeTable, TheMenusOfTable3_1ComeFromThePlacesInTheirOrder) {
  using P = hw::Place;
  using V = std::vector<std::string>;
  EXPECT_EQ(labels(P::Segment, true), (V{"move joint", "edit shape"}));
  EXPECT_EQ(labels(P::VerticalCurve, true), (V{"move joint", "edit shape", "hide curve"}));
  EXPECT_EQ(labels(P::Point, true), (V{"drag point", "edit shape", "move ring", "insert ring",
                                       "delete ring", "hide ring"}));
  EXPECT_EQ(labels(P::Ring, true),
            (V{"move ring", "edit shape", "insert ring", "delete ring", "hide ring"}));
  EXPECT_EQ(labels(P::View, false), (V{"change view", "move object"}));
  EXPECT_EQ(labels(P::View, true), (V{"change view", "move object", "unpick"}));
  EXPECT_EQ(labels(P::Border, false), (V{"posture I/O", "shape I/O", "help"}));
  EXPECT_EQ(hw::placeOf(pick(K::Ring, "right_thigh", 0)), P::Ring);
}

TEST(ModeTable, AShapedSegmentsMenusSendItsEditsIntoEveryStandardOrThisOne) {
  using P = hw::Place;
  using V = std::vector<std::string>;
  using S = hw::MenuStandards;
  const V standards = {"add standard", "next standard", "previous standard", "SHAPE off/on",
                       "delete standard"};
  V here = {"move joint", "edit shape", "edit every standard"};
  V every = {"move joint", "edit shape", "edit this standard"};
  here.insert(here.end(), standards.begin(), standards.end());
  every.insert(every.end(), standards.begin(), standards.end());
  EXPECT_EQ(labels(P::Segment, true, S::Here), here);
  EXPECT_EQ(labels(P::Segment, true, S::Every), every);
  EXPECT_EQ(labels(P::Segment, true, S::None), (V{"move joint", "edit shape"}))
      << "no standards commands where no standards shape the segment";
  V off = {"move joint", "edit shape"};
  off.insert(off.end(), standards.begin(), standards.end());
  EXPECT_EQ(labels(P::Segment, true, S::Any), off) << "SHAPE off: the commands, to turn it on";
  EXPECT_EQ(hw::menuItems(P::View, true, S::None, true).size(), 4u) << "and photographs";
  EXPECT_EQ(labels(P::Point, true, S::Here).back(), "edit every standard");
  EXPECT_EQ(labels(P::Ring, true, S::Every).back(), "edit this standard");
  EXPECT_EQ(labels(P::Ring, true, S::Every).size(), 6u);
  EXPECT_EQ(labels(P::View, true, S::Here), (V{"change view", "move object", "unpick"}));
}
