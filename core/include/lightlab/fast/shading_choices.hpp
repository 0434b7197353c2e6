#pragma once
/// \file shading_choices.hpp
/// The choices the shading plan makes and the SIMD kernel carries out, one enum per choice, shared by
/// the plan (shading_plan.hpp), the frame's lights (span_setup.hpp) and the kernel
/// (kernel_interface.hpp). No Scene, no double: the kernel includes it.
#include <cstdint>

namespace lightlab::fast {

/// How the fast path evaluates one light. The first four are the kernel's; a span lists its lights
/// in this order.
enum class LightPath : std::uint8_t {
    DirectionalConstH,  ///< l and e fixed: n·h with h computed once per frame (E25)
    Directional,        ///< l fixed (E4), e per pixel
    Point,              ///< l, distance and attenuation per pixel (E3, E6)
    Spot,               ///< a point light plus the cone test and cos^n α (E7)
    Scalar,             ///< core's scalar explained code, per pixel (goniometric and area lights,
                        ///< spots with a cone too narrow for float)
    Skipped,            ///< delivers nothing anywhere: switched off, or intensity 0
};

/// The number of paths the SIMD kernel shades (DirectionalConstH … Spot).
inline constexpr int kKernelLightPaths = 4;
constexpr bool isKernelPath(LightPath path) { return int(path) < kKernelLightPaths; }
constexpr bool isDirectional(LightPath path) {
    return path == LightPath::DirectionalConstH || path == LightPath::Directional;
}

/// How a cosine is raised to a power x^p (E17: exponent 0 gives 1, also for x = 0).
enum class PowerMethod : std::uint8_t {
    One,         ///< p = 0: the factor is 1
    Integer,     ///< repeated squaring, exact in float
    General,     ///< exp(p · log x), Highway's accurate exp/log, a few float ulps
    Polynomial,  ///< exp2(p · log2 x) with short polynomials (Approximations::polynomialPow)
    Schlick,     ///< x / (n − n x + x) (Approximations::schlickSpecular)
};

}  // namespace lightlab::fast
