// The one table of key bindings: chords as X reports them, the defaults covering every
// command, and a user's file that binds, unbinds and is refused with a message naming its line.
#include "human/widgets/key_bindings.h"

#include <gtest/gtest.h>

#include <set>

#include "human/widgets/commands.h"
#include "human/widgets/modes.h"

namespace hw = human::widgets;

TEST(KeyBindings, ChordsFollowWhatXReports) {
  EXPECT_EQ(hw::KeyBindings::chord("z", true, false, false), "ctrl+z");
  EXPECT_EQ(hw::KeyBindings::chord("B", false, false, false), "shift+b") << "shift+b arrives as B";
  EXPECT_EQ(hw::KeyBindings::chord("Delete", false, false, false), "delete");
  EXPECT_EQ(hw::KeyBindings::chord("F1", false, false, true), "alt+f1");
  EXPECT_EQ(hw::KeyBindings::normalise("Ctrl+Shift+Z"), "ctrl+shift+z");
  EXPECT_EQ(hw::KeyBindings::normalise("Control+Z"), "ctrl+shift+z") << "a capital is a shift";
  EXPECT_EQ(hw::KeyBindings::normalise("ctrl++"), "ctrl++");
  EXPECT_EQ(hw::KeyBindings::normalise("hyper+x"), "");
  EXPECT_EQ(hw::KeyBindings::normalise(""), "");
}

TEST(KeyBindings, TheDefaultsReachEveryCommand) {
  const hw::KeyBindings k = hw::KeyBindings::defaults();
  for (const hw::CommandInfo& c : hw::commandTable()) {
    EXPECT_FALSE(k.keysFor(c.name).empty()) << c.name << " has no key";
  }
  for (const auto& [chord, command] : k.all()) {
    EXPECT_TRUE(hw::isCommand(command)) << chord << " -> " << command;
    EXPECT_EQ(hw::KeyBindings::normalise(chord), chord) << "stored in normal form";
  }
  for (const hw::ModeInfo& m : hw::modeTable()) EXPECT_TRUE(hw::isCommand(m.command)) << m.name;
}

TEST(KeyBindings, AUserFileBindsAndUnbinds) {
  hw::KeyBindings k = hw::KeyBindings::defaults();
  k.loadText(R"({"bindings": {"U": "edit.undo", "ctrl+z": null, "F2": "mode.help"}})", "keys.json");
  EXPECT_EQ(k.command("shift+u"), "edit.undo");
  EXPECT_EQ(k.command("ctrl+z"), "");
  EXPECT_EQ(k.command("f2"), "mode.help");
  EXPECT_EQ(k.command("h"), "mode.help") << "the other defaults stay";
}

TEST(KeyBindings, ABadUserFileNamesItsLine) {
  auto message = [](const std::string& text) {
    hw::KeyBindings k = hw::KeyBindings::defaults();
    try {
      k.loadText(text, "keys.json");
    } catch (const hw::BindingError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("{\"bindings\": {\n  \"x\": \"edit.unknown\"}}"),
            "keys.json:2:8: unknown command \"edit.unknown\" (see human edit --help-keys)");
  EXPECT_EQ(message("{\"bindings\": {\"hyper+x\": \"edit.undo\"}}"),
            "keys.json:1:15: \"hyper+x\" is not a key chord");
  EXPECT_EQ(message("{\"bindings\": {\"x\": 3}}"),
            "keys.json:1:20: the command must be a string or null");
  EXPECT_EQ(message("{\"keys\": {}}").rfind("keys.json:1:1: expected", 0), 0u);
  EXPECT_EQ(message("{\n\n  oops"),
            "keys.json:3:3: expected a member name in double quotes, found 'o'");
  EXPECT_EQ(message("\xEF\xBB\xBF{\"bindings\": {\"x\": \"edit.undo\"}}"), "accepted")
      << "a UTF-8 byte-order mark is skipped";
  EXPECT_EQ(message(std::string("{\0\"\0b\0", 7)),
            "keys.json:1:1: the file is UTF-16 (little-endian); save it as UTF-8");
}
