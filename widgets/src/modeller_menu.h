// The pop-up menus of table 3-1, built from the mode table's places and a few action items.
#pragma once

#include <vector>

#include "human/widgets/modes.h"
#include "human/widgets/selection.h"
#include "popup_menu.h"

namespace human::widgets {

/// A menu item's id: an action (below this) or kModeItemBase + the mode it enters.
constexpr int kModeItemBase = 100;

/// The menu that a pick of this kind opens.
Place placeOf(const Selection& hit);
/// Whether the pick is of a segment that standard shapes shape, and where its edits go now
/// (Editor::StandardsEdit): its menus offer to send them the other way.
/// Any: a segment that standards shape, whichever way its edits go (or with SHAPE off).
enum class MenuStandards { None, Here, Every, Any };
/// The items of the menu at `place`, in order; `picked`: something is picked (so a view's
/// menu can unpick it).
/// `photographs`: reference photographs are shown (a view's menu steps their opacity).
std::vector<PopupMenu::Item> menuItems(Place place, bool picked,
                                       MenuStandards standards = MenuStandards::None,
                                       bool photographs = false);
/// Does the action item `id`; false when it did not apply.
bool runMenuAction(Modeller& m, int id);

}  // namespace human::widgets
