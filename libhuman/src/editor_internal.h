// What editor.cpp and editor_standards.cpp share.
#pragma once

#include <optional>
#include <string>

#include "human/editor.h"

namespace human {

// Edits outside a command are wrapped in one of their own.
class Editor::Scope {
 public:
  Scope(Editor& e, const std::string& label) : e_(e) { e_.begin(label); }
  ~Scope() { e_.end(); }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  Editor& e_;
};

// The ring INSERT RING puts half way between rings a and a + 1 of the segment, on the
// surface's vertical curves of its chain; none when the segment is in no chain.
std::optional<Ring> ringBetween(const Body& body, int segment, int a);

}  // namespace human
