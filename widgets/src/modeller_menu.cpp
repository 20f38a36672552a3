#include "modeller_menu.h"

#include <algorithm>

#include "modeller.h"

namespace human::widgets {
namespace {

// An item that does something at once rather than entering a mode.
struct MenuAction {
  const char* label;
  std::vector<MenuSlot> places;
  bool needsPick;  // shown only while something is picked
  bool (*run)(Modeller&);
  // Shown only on a segment that standards shape, where edits go this way (None: always).
  MenuStandards when = MenuStandards::None;
  bool needsPhotographs = false;  // shown only with reference photographs
};

template <Modeller::StandardsAction A>
bool standardsAction(Modeller& m) {
  m.standards(A);
  return true;
}
constexpr auto editWhere = standardsAction<Modeller::StandardsAction::EditWhere>;

const std::vector<MenuAction>& actions() {
  using P = Place;
  static const std::vector<MenuAction> table = {
      {"insert ring",
       {{P::Point, 3}, {P::Ring, 2}},
       false,
       [](Modeller& m) { return m.insertRing(); }},
      {"delete ring",
       {{P::Point, 4}, {P::Ring, 3}},
       false,
       [](Modeller& m) { return m.deleteRing(); }},
      {"hide ring",
       {{P::Point, 5}, {P::Ring, 4}},
       false,
       [](Modeller& m) { return m.hideCurve(); }},
      {"hide curve", {{P::VerticalCurve, 2}}, false, [](Modeller& m) { return m.hideCurve(); }},
      // Thesis 6.2: edits of a shaped segment go into this posture's standard or every one (x).
      {"edit every standard",
       {{P::Segment, 2}, {P::Point, 6}, {P::Ring, 5}},
       false,
       editWhere,
       MenuStandards::Here},
      {"edit this standard",
       {{P::Segment, 2}, {P::Point, 6}, {P::Ring, 5}},
       false,
       editWhere,
       MenuStandards::Every},
      // The standards commands (keys a, ], [, n, shift+a) on a shaped segment's menu.
      {"add standard",
       {{P::Segment, 3}},
       false,
       standardsAction<Modeller::StandardsAction::Add>,
       MenuStandards::Any},
      {"next standard",
       {{P::Segment, 4}},
       false,
       standardsAction<Modeller::StandardsAction::Next>,
       MenuStandards::Any},
      {"previous standard",
       {{P::Segment, 5}},
       false,
       standardsAction<Modeller::StandardsAction::Previous>,
       MenuStandards::Any},
      {"SHAPE off/on",
       {{P::Segment, 6}},
       false,
       standardsAction<Modeller::StandardsAction::ShapeOnOff>,
       MenuStandards::Any},
      {"delete standard",
       {{P::Segment, 7}},
       false,
       standardsAction<Modeller::StandardsAction::Delete>,
       MenuStandards::Any},
      {"photographs",
       {{P::View, 3}},
       false,
       [](Modeller& m) {
         m.stepReferenceOpacity();
         return true;
       },
       MenuStandards::None,
       true},
      {"unpick",
       {{P::View, 2}},
       true,
       [](Modeller& m) {
         m.unpick();
         return true;
       }},
  };
  return table;
}

}  // namespace

Place placeOf(const Selection& hit) {
  switch (hit.kind) {
    case Selection::Kind::Segment:
      return Place::Segment;
    case Selection::Kind::VerticalCurve:
      return Place::VerticalCurve;
    case Selection::Kind::Point:
      return Place::Point;
    case Selection::Kind::Ring:
      return Place::Ring;
    case Selection::Kind::None:
      break;
  }
  return Place::View;
}

std::vector<PopupMenu::Item> menuItems(Place place, bool picked, MenuStandards standards,
                                       bool photographs) {
  std::vector<std::pair<int, PopupMenu::Item>> ordered;
  for (const ModeInfo& m : modeTable()) {
    for (const MenuSlot& s : m.places) {
      if (s.place == place) {
        ordered.push_back({s.order, {m.menu, kModeItemBase + static_cast<int>(m.mode)}});
      }
    }
  }
  const std::vector<MenuAction>& all = actions();
  for (size_t i = 0; i < all.size(); ++i) {
    if ((all[i].needsPick && !picked) || (all[i].needsPhotographs && !photographs)) continue;
    const MenuStandards when = all[i].when;
    if (when == MenuStandards::Any ? standards == MenuStandards::None
                                   : when != MenuStandards::None && when != standards) {
      continue;
    }
    for (const MenuSlot& s : all[i].places) {
      if (s.place == place) ordered.push_back({s.order, {all[i].label, static_cast<int>(i) + 1}});
    }
  }
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<PopupMenu::Item> items;
  for (auto& [order, item] : ordered) items.push_back(std::move(item));
  return items;
}

bool runMenuAction(Modeller& m, int id) {
  const std::vector<MenuAction>& all = actions();
  if (id < 1 || id > static_cast<int>(all.size())) return false;
  return all[id - 1].run(m);
}

}  // namespace human::widgets
