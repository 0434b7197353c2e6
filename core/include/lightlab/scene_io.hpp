#pragma once
/// \file scene_io.hpp
/// Reading and writing scene files (docs/scene-format.md). Strict: unknown fields, wrong types,
/// NaN/Inf, out-of-range values are InputErrors naming the file, the field path and the value.
#include <string>

#include "lightlab/errors.hpp"
#include "lightlab/scene.hpp"

namespace lightlab {

/// Parse scene JSON text. `fileName` is used in messages and to resolve relative paths (IES files).
Scene parseScene(const std::string& jsonText, const std::string& fileName);
/// Read and parse a scene file; a missing or unreadable file is an InputError too.
Scene loadScene(const std::string& path);
/// The scene as JSON text (round-trips through parseScene; variants are not written).
std::string sceneToJson(const Scene&);
void saveScene(const Scene&, const std::string& path);

}  // namespace lightlab
