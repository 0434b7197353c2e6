#pragma once
/// \file student_dump.hpp
/// Student mode in the state dump (docs/lab.md, "student"): whether it is on, which exercises are
/// still core's, the whole-image check (heat map statistics, the student code's problems) and the
/// comparison at the inspected pixel and at every pin, so xvfb tests can check what the lab shows.
#include <nlohmann/json.hpp>

#include "app/ui/app_context.hpp"

namespace lightlab::lab {

nlohmann::ordered_json studentDump(const AppContext&);

}  // namespace lightlab::lab
