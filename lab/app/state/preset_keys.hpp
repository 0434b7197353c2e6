#pragma once
/// \file preset_keys.hpp
/// Which key opens which preset (docs/lab.md#presets-and-presentation-mode): 1 … 9 and 0 open the first ten, Shift+1 … Shift+9
/// the eleventh to the nineteenth; the help names the Presets menu and PageDown / PageUp for the rest. The shortcuts, the Presets menu and the help all ask here, so the
/// keys they name are the keys that work.
#include <string>

#include "app/i18n/i18n.hpp"

namespace lightlab::lab {

/// The presets a digit key can open: ten without Shift, nine with it.
inline constexpr int kPresetKeyCount = 19;

/// The preset index (0-based) that digit key `digit` (0 … 9) opens, or -1 (Shift+0 opens nothing).
int presetIndexForKey(int digit, bool shift);

/// The key of preset `index` as the keyboard says it ("3", "0", "Shift+3"; German "Umschalt+3"), or ""
/// when no key opens it.
std::string presetKeyName(int index, const Translator& tr);

/// One line for the help naming every key of `count` presets ("1, 2, …, 0: presets 1 to 10   Shift+1, …").
std::string presetKeysHelp(int count, const Translator& tr);

}  // namespace lightlab::lab
