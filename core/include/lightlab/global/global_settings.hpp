#pragma once
/// \file global_settings.hpp
/// The scene's `global` object (docs/scene-format.md#global, docs/global.md): what goes beyond the
/// local model E16 -- shadows and diffuse interreflection (E35-E40). Absent, a scene is shaded by the
/// local model alone, exactly as without this file.
#include <cstdint>

#include "lightlab/color.hpp"

namespace lightlab::global {

/// `bounces` meaning "no fixed limit": paths end by Russian roulette only (E38).
inline constexpr int kUnlimitedBounces = -1;

struct GlobalSettings {
    bool shadows = true;         ///< direct light times each light's visibility V_j (E35, E36)
    int bounces = 0;             ///< 0: direct light only; k >= 1: at most k diffuse bounces; -1: unlimited
    int rouletteAfter = 3;       ///< Russian roulette from this many bounces on (E38)
    int samples = 1;             ///< paths per pixel per pass
    int passes = 64;             ///< passes of a headless render (`lightlab render --passes` overrides)
    int areaShadowSamples = 16;  ///< stratified points per area light for its visible fraction (E36)
    std::uint64_t seed = 0;      ///< with the pixel and the pass, the seed of every random number (E39)
    bool ambient = true;         ///< keep the ambient term r_d ∘ I_a (file default: true only when bounces == 0)
    /// L_e, radiance every surface emits (uniform, Lambertian); zero except for the white furnace (E40).
    Color surfaceEmission{0, 0, 0};

    /// Whether paths continue after the direct light at all.
    bool hasBounces() const { return bounces != 0; }
};

/// The limits the scene reader enforces (and estimatePixel / ProgressiveRender check again).
inline constexpr int kMaxBounces = 1000;
inline constexpr int kMaxSamples = 1 << 20;
inline constexpr int kMaxPasses = 1 << 20;
inline constexpr int kMaxAreaShadowSamples = 4096;

/// Throws std::invalid_argument naming the field (`global.samples`) and its value when a setting is out
/// of range (code that builds settings by hand gets the same checks as a scene file).
void validate(const GlobalSettings&);

}  // namespace lightlab::global
