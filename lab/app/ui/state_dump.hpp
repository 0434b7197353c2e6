#pragma once
/// \file state_dump.hpp
/// The state dump (script action dump_state): what the lab shows, as JSON, so tests check values
/// without reading pixels of text. The inspector's values use the keys of `lightlab shade` (see
/// value_rows.hpp); docs/lab.md describes every field.
#include <string>

#include <nlohmann/json.hpp>

#include "app/ui/app_context.hpp"

namespace lightlab::lab {

nlohmann::ordered_json stateDump(const AppContext&);
/// Write the dump; throws std::runtime_error naming the file when it cannot be written.
void writeStateDump(const AppContext&, const std::string& path);

}  // namespace lightlab::lab
