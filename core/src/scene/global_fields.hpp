#pragma once
// The scene's `global` object (docs/scene-format.md#global): what goes beyond the local model
// (docs/global.md), read through FieldReader (every error names file, field and value) and written back.
#include <nlohmann/json.hpp>

#include "field_reader.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::detail {

/// The scene's `global` object (absent: nullopt).
std::optional<global::GlobalSettings> readGlobalSettings(FieldReader& r);

/// Every field, as parseScene reads it back.
nlohmann::ordered_json globalSettingsJson(const global::GlobalSettings& s);

}  // namespace lightlab::detail
