#pragma once
/// \file presets.hpp
/// The lecture presets: the scene files in scenes/.
#include <string>
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab {

struct PresetInfo {
    std::string name;  ///< file stem, e.g. "phong-table"
    std::string path;
    LocalizedText title, description;
};

/// The folder holding the presets: $LIGHTLAB_SCENES, else scenes/ beside the executable's
/// build tree or install prefix, else the source tree's scenes/.
std::string presetsDirectory();
/// All presets, sorted by file name (the files start with a two-digit lecture order).
std::vector<PresetInfo> listPresets();
/// The preset's path by name (stem without the order prefix, or with it); throws InputError.
std::string presetPath(const std::string& name);

}  // namespace lightlab
