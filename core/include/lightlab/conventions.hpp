#pragma once
/// \file conventions.hpp
/// The conventions of all of LightLab, stated once (docs/equations.md#conventions).
///
/// - Colour: linear RGB, three samples of the spectrum I(λ). No sRGB transfer curve anywhere: the
///   8-bit image shows round(255 · displayed value), so the numbers on screen are the lecture's numbers.
/// - Units: positions in scene units (metres if you like); angles in files and on screen in degrees,
///   inside the code in radians or as cosines; intensities and radiances are relative (unitless).
/// - Directions: every direction vector points AWAY from the surface point x:
///     n  surface normal,
///     l  from x toward the light (for a directional light: the fixed direction toward the light),
///     e  from x toward the eye   (for an infinite viewer: the fixed direction toward the camera),
///     r  reflection of l about n,  r = 2 (n·l) n − l,
///     h  half vector,              h = (l + e) / |l + e|.
///   All of them are unit length at the point of use.
/// - Dot products: the model uses max(0, ·) on every one (E2: n·l := max(0, n·l)). ShadeResult
///   keeps the raw cosine and the clamped value side by side, so the clamp can be seen.
/// - No specular term from a light behind the surface (n·l ≤ 0).
/// - pow(0, 0) = 1: a light with exponent 0 shines with its full intensity everywhere (a spot with
///   exponent 0 and cutoff 180° is a point light).
/// - Colours stay unclamped (may exceed 1) until the named display step (display.hpp).
/// - Materials: r_d is the DIFFUSE colour, r_s the SPECULAR colour (the lecture's legend swaps the two
///   parenthesised names, docs/equations.md#conventions; its formula I = r_d·I_a + Σ (r_d cos φ + r_s cos^p Θ) I_j is what we use, E16).
namespace lightlab {

/// The numbers below are thresholds of the model's degenerate cases, documented in docs/numerics.md.
/// A vector shorter than this cannot be normalised: an input error in a file, a skip in shading.
inline constexpr double kMinVectorLength = 1e-12;

}  // namespace lightlab
