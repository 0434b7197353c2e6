#pragma once
/// \file lab_window.hpp
/// The lab's window and frame loop: SFML events -> adapter -> ImGui frame (panels edit LabState) ->
/// core renders what the panels asked for within the frame budget -> draw -> screenshot / dump.
#include <memory>

#include "app/script/script.hpp"
#include "app/state/lab_options.hpp"

namespace lightlab::lab {

/// Run the lab until the window closes, the script quits or --frames are done. Returns the exit code.
int runLabWindow(const LabOptions&, std::vector<ScriptAction> script);

}  // namespace lightlab::lab
