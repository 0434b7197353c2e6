#pragma once
/// \file student_panel.hpp
/// Student mode's UI (docs/exercises.md; the numbers come from student_session.hpp): the banner above the big
/// area, the inspector's tab "Yours vs core", the heat map of |yours − core|, the menu item.
#include <string>
#include <vector>

#include "app/ui/app_context.hpp"
#include "app/ui/value_rows.hpp"

namespace lightlab::lab::ui {

/// Turn student mode on or off (menu, key S, --student, the script's student_mode). Turning it on
/// shows the inspector's comparison tab. Returns false when the program has no student library.
bool setStudentMode(AppContext&, bool on);
/// The View menu's items (the switch, and the heat map as the main view).
void drawStudentMenuItems(AppContext&);
/// The banner at the top of `area` in student mode; returns its height (0 when off), so the error
/// banner goes below it.
float drawStudentBanner(AppContext&, const Rect& area);
/// What the banner says, line by line (drawn by drawStudentBanner, written by the state dump).
struct StudentBannerLine {
    enum class Kind { Title, Plain, Good, Warn, Bullet, Disabled } kind = Kind::Plain;
    std::string text;
    std::string tooltip;
};
std::vector<StudentBannerLine> studentBannerLines(const AppContext&);
/// The inspector's tab: every vector and term, yours next to core's, the first difference marked.
void drawStudentTab(AppContext&);
/// The heat map of |yours − core| with its legend and statistics; hovering inspects, a click pins.
void drawStudentDifference(AppContext&, ImVec2 size);
/// The Values tab's second column in student mode (drawValueTable's `second`): your values under
/// the keys of valueRows(), marked (first difference, differs, core's).
std::vector<ValueRow> studentValueRows(const AppContext&, const Pin&);

}  // namespace lightlab::lab::ui
