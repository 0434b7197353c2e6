#pragma once
// Core's scalar explained code inside the fast path, for what the SIMD kernels do not handle:
// goniometric and area lights (per light), and spans that float cannot shade exactly (per span).
// The image stays right for every scene; only the speed differs.
#include <vector>

#include "lightlab/fast/fast_geometry.hpp"
#include "lightlab/fast/shading_plan.hpp"

namespace lightlab {
class SpectralPalette;
}

namespace lightlab::fast {

/// Adds the given lights' terms (shadeOneLight, double) to the span's linear colours r, g, b.
/// Returns the number of pixel-light evaluations done. With a palette (a scene with spectra, `Scene`
/// its geometricScene()) the terms weigh the palette's integrated colours (E34).
std::size_t addScalarLights(const Scene&, const ShadingPlan&, const HitBuffer&, const FastGeometry&, const Span&,
                            const std::vector<int>& lights, float* r, float* g, float* b,
                            const SpectralPalette* palette = nullptr);

/// The whole span with shadeExplainedWithEye (double) into r, g, b.
std::size_t shadeSpanScalar(const Scene&, const ShadingPlan&, const HitBuffer&, const FastGeometry&, const Span&,
                            float* r, float* g, float* b, const SpectralPalette* palette = nullptr);

}  // namespace lightlab::fast
