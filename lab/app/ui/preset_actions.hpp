#pragma once
/// \file preset_actions.hpp
/// Switching presets (menu, buttons, keys, presentation mode, scripts all go through here).
#include <string>

#include "app/ui/app_context.hpp"

namespace lightlab::lab {

/// Open preset number `index` (0-based, in `lightlab presets` order). Returns false when out of range
/// or when it fails to load (the message is in state.error).
bool openPresetAt(AppContext&, int index);
/// Open a preset by name; false (and state.error) on failure.
bool openPresetNamed(AppContext&, const std::string& name);
/// Open a scene file; false (and state.error) on failure, the current scene is kept.
bool openFile(AppContext&, const std::string& path);
/// The index of the current preset in ctx.presets, or -1.
int currentPresetIndex(const AppContext&);
/// The index of the preset called `name` in `presets`, or -1.
int presetIndexOf(const std::vector<PresetInfo>& presets, const std::string& name);
/// Step through the presets (presentation mode's arrow keys): +1 next, −1 previous, wrapping.
void stepPreset(AppContext&, int delta);
/// Step through the variants of the file (−1 = base scene), wrapping.
void stepVariant(AppContext&, int delta);

}  // namespace lightlab::lab
