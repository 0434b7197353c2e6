#pragma once
/// \file scene_session.hpp
/// Opening presets and scene files, switching variants, saving. A file that fails to load leaves the
/// current scene untouched and puts core's message (file, field, value) into state.error.
#include <string>

#include "app/state/lab_state.hpp"

namespace lightlab::lab {

/// Load a preset by name (`lightlab presets`). Returns false (and sets state.error) on failure.
bool openPreset(LabState&, const std::string& name);
/// Load a scene file. Returns false (and sets state.error) on failure; the shown scene is kept.
bool openSceneFile(LabState&, const std::string& path, const std::string& presetName = "");
/// Show variant k of the loaded file (-1: the base scene). Pins stay at their pixels and are traced again.
void selectVariant(LabState&, int variant);
/// Write the scene as edited (without variants; see docs/scene-format.md). Sets state.status or .error.
bool saveSceneFile(LabState&, const std::string& path);
/// Put the camera back where the file had it.
void resetCamera(LabState&);
/// Pin (or re-pin) the pixel; returns false when (px, py) lies outside the image.
bool pinPixel(LabState&, int px, int py, bool addToPins);
/// Trace every pin again at its pixel (after the geometry or camera of a variant changed).
void retracePins(LabState&);
/// The scene of a comparison side (-1: the edited scene, k: variant k).
const Scene& compareScene(const LabState&, int side);
/// A variant's label in the current language, or the word for "current scene".
std::string variantLabel(const LabState&, int side, const Translator&);

}  // namespace lightlab::lab
