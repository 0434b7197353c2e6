#pragma once
// Per span and frame: which lights can reach the span (tile culling), and the kernel's view of them
// (float, relative to the span's origin, colours folded with the span's material).
#include <vector>

#include "kernel_interface.hpp"
#include "lightlab/fast/fast_geometry.hpp"
#include "lightlab/fast/shading_plan.hpp"

namespace lightlab::fast {

struct SpanWork {
    kernel::Span kernel;                 ///< ready for shadeSpan (pointers filled by the caller)
    std::vector<kernel::Light> lights;   ///< kernel.lights points here
    std::vector<int> scalarLights;       ///< scene light indices for core's scalar code
    bool scalarOnly = false;             ///< the whole span goes to core's scalar code
    int culled = 0;                      ///< lights skipped by tile culling
};

/// Whether light j provably delivers nothing to any pixel of the span (conservative, in double):
/// behind every surface point (max n·l ≤ 0 over the span's position and normal bounds), or, for a
/// spot, outside its cone everywhere in the span's bounding box.
bool lightCannotReach(const Light& light, const Span& span);

/// The plan's lights in the kernel's form, made once per frame: what does not depend on the span
/// (attenuation, cone cosine, spot power, constant h), in the kernel's order (constant-h directional,
/// directional, point, spot), then the lights that go to core's scalar code.
struct FrameLights {
    enum class Kind { Directional, Point, Spot, Scalar };
    struct Entry {
        Kind kind = Kind::Scalar;
        int group = 0;             ///< index into the kernel's four groups
        int lightIndex = 0;
        kernel::Light kernel;      ///< without colours and without the span-relative position
        Color intensity{0, 0, 0};
        Vec3 direction{0, 0, 1};   ///< Directional
        Point3 position{0, 0, 0};  ///< Point, Spot (absolute)
        Attenuation attenuation;
        SpotLight spot;            ///< Spot: for the cone culling
    };
    std::vector<Entry> lights;
    std::vector<int> scalarLights;  ///< LightPath::Scalar: every span hands them to core
};
void prepareFrameLights(const Scene&, const ShadingPlan&, FrameLights&);

/// Fill `work` for one span. Keeps the vectors' capacity (one SpanWork per worker thread).
void setupSpan(const Scene&, const ShadingPlan&, const FrameLights&, const Span&, SpanWork& work);

/// The kernel's form of a power plan; `ofSquare`: the base will be (n·h)², so halve the exponent.
kernel::Power kernelPower(const PowerPlan&, bool ofSquare);

}  // namespace lightlab::fast
