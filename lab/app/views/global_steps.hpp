#pragma once
/// \file global_steps.hpp
/// The step-through's additions beyond the local model (docs/global.md): per light its visibility,
/// then the indirect light with its standard error against the ambient term it stands in for, then
/// the sum. The numbers are core's estimatePixel; nothing is recomputed here.
#include <vector>

#include "app/views/steps.hpp"
#include "lightlab/global/global_settings.hpp"
#include "lightlab/global/pixel_estimate.hpp"

namespace lightlab::lab {

/// The steps "visibility" (one per light), "indirect" and "global_sum", in the translator's language.
std::vector<Step> globalSteps(const Scene&, const ShadeResult& local, const global::GlobalPixel&,
                              const global::GlobalSettings&, const Translator&);

}  // namespace lightlab::lab
