// What editor.cpp and editor_standards.cpp share.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <utility>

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

// An angle in [-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a == -M_PI ? M_PI : a;
}

// The chain holding a segment and the position of its first ring in the chain's table.
bool findChain(const Body& body, int segment, Chain& out, int& firstRing);

// Where ring `ring` of the segment may go along the segment's z (its tz) and stay between its
// neighbours along the chain, 1 mm short of each: (lowest, highest); infinite at a chain end.
std::pair<double, double> ringRoom(const Body& body, int segment, int ring);

// The ring INSERT RING puts half way between rings a and a + 1 of the segment, on the
// surface's vertical curves of its chain; none when the segment is in no chain.
std::optional<Ring> ringBetween(const Body& body, int segment, int a);

}  // namespace human
