#pragma once
// Per span and frame: which lights can reach the span (tile culling), and the kernel's view of them
// (float, relative to the span's origin, colours folded with the span's material).
#include <optional>
#include <vector>

#include "kernel_interface.hpp"
#include "lightlab/fast/fast_geometry.hpp"
#include "lightlab/fast/shading_plan.hpp"

namespace lightlab {
class SpectralPalette;
}

namespace lightlab::fast {

struct SpanWork {
    kernel::SpanJob kernel;                 ///< ready for shadeSpan (pointers filled by the caller)
    std::vector<kernel::SpanLight> lights;  ///< kernel.lights points here
    std::vector<int> scalarLights;          ///< scene light indices for core's scalar code
    bool scalarOnly = false;                ///< the whole span goes to core's scalar code
    int culled = 0;                         ///< lights skipped by tile culling
};

/// The plan's lights in the kernel's form, made once per frame: what does not depend on the span
/// (attenuation, cone cosine, spot power, constant h), the kernel's paths in LightPath order, and
/// apart from them the lights that go to core's scalar code.
struct FrameLights {
    struct Entry {
        LightPath path = LightPath::Point;  ///< one of the kernel's paths
        int lightIndex = 0;
        kernel::SpanLight kernel;  ///< without colours and without the span-relative position
        Color intensity{0, 0, 0};
        Vec3 direction{0, 0, 1};   ///< directional paths: l
        Point3 position{0, 0, 0};  ///< Point, Spot (absolute)
        Attenuation attenuation;
        std::optional<SpotLight> cone;  ///< a scene spot light: for the cone culling
    };
    std::vector<Entry> lights;
    std::vector<int> scalarLights;  ///< LightPath::Scalar: every span hands them to core
};
void prepareFrameLights(const Scene&, const ShadingPlan&, FrameLights&);

/// Fill `work` for one span. Keeps the vectors' capacity (one SpanWork per worker thread). With a
/// palette (a scene with spectra: `scene` is its geometricScene()), the light colours I ∘ r_d, I ∘ r_s
/// and r_d ∘ I_a are the palette's integrated colours of the span's object (E34).
void setupSpan(const Scene&, const ShadingPlan&, const FrameLights&, const Span&, SpanWork& work,
               const SpectralPalette* palette = nullptr);

/// The kernel's form of a power plan; `ofSquare`: the base will be (n·h)², so halve the exponent.
kernel::Power kernelPower(const PowerPlan&, bool ofSquare);

}  // namespace lightlab::fast
