#pragma once
/// \file labels.hpp
/// What the UI calls core's enumerations and the exercises in the current language. toString()
/// gives the scene file's spelling ("closed-form", "rectangle"), which is right in a file and in the
/// state dump but English in the German UI.
#include <string>

#include "app/i18n/i18n.hpp"
#include "lightlab/lights/area_light.hpp"
#include "lightlab/lights/goniometric_table.hpp"

namespace lightlab::lab {

std::string label(AreaShape, const Translator&);
std::string label(AreaEstimator, const Translator&);
std::string label(TableInterpolation, const Translator&);
/// An exercise's title ("exercise.ex08"); `fallback` (the manifest's English title) for an exercise the
/// table does not know.
std::string exerciseTitle(const std::string& id, const std::string& fallback, const Translator&);

}  // namespace lightlab::lab
