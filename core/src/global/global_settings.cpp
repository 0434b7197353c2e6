#include "lightlab/global/global_settings.hpp"

#include <stdexcept>
#include <string>

namespace lightlab::global {

namespace {
void requireRange(const char* field, long long value, long long lo, long long hi) {
    if (value < lo || value > hi)
        throw std::invalid_argument("global." + std::string(field) + ": " + std::to_string(value) +
                                    " is out of range, expected a whole number from " + std::to_string(lo) + " to " +
                                    std::to_string(hi));
}
}  // namespace

void validate(const GlobalSettings& s) {
    requireRange("bounces", s.bounces, kUnlimitedBounces, kMaxBounces);
    requireRange("roulette_after", s.rouletteAfter, 0, kMaxBounces);
    requireRange("samples", s.samples, 1, kMaxSamples);
    requireRange("passes", s.passes, 1, kMaxPasses);
    requireRange("area_shadow_samples", s.areaShadowSamples, 1, kMaxAreaShadowSamples);
    if (!isFinite(s.surfaceEmission) || minChannel(s.surfaceEmission) < 0)
        throw std::invalid_argument("global.surface_emission: expected finite channels >= 0");
}

}  // namespace lightlab::global
