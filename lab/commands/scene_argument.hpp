#pragma once
#include <string>

#include "lightlab/scene.hpp"

namespace lightlab::cli {

/// A scene named on the command line: a file path, or the name of a preset (`phong-table`).
/// `--variant NAME` selects one of the file's variants.
Scene loadSceneArgument(const std::string& pathOrPreset, const std::string& variant = "");

}  // namespace lightlab::cli
