#pragma once
// Core's scalar explained code inside the fast path, for what the SIMD kernels do not handle:
// goniometric and area lights (per light), and spans that float cannot shade exactly (per span).
// The image stays right for every scene; only the speed differs.
#include <vector>

#include "lightlab/fast/fast_geometry.hpp"
#include "lightlab/fast/shading_plan.hpp"

namespace lightlab::fast {

/// Adds the given lights' terms (shadeOneLight, double) to the span's linear colours r, g, b.
/// Returns the number of pixel-light evaluations done.
std::size_t addScalarLights(const Scene&, const ShadingPlan&, const HitBuffer&, const FastGeometry&, const Span&,
                            const std::vector<int>& lights, float* r, float* g, float* b);

/// The whole span with shadeExplainedWithEye (double) into r, g, b.
std::size_t shadeSpanScalar(const Scene&, const ShadingPlan&, const HitBuffer&, const FastGeometry&, const Span&,
                            float* r, float* g, float* b);

}  // namespace lightlab::fast
