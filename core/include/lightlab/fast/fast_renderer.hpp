#pragma once
/// \file fast_renderer.hpp
/// The fast path (docs/performance.md): shades the covered pixels of a hit buffer many at a time
/// (float structure of arrays, SIMD over pixels, tiles over all cores), specialised per frame by
/// the shading plan. It agrees with the explained double path to ≤ 1 level of 8-bit output
/// (tests/fast); the approximations it can be asked for are measured by `lightlab bench`.
///
/// Use: setGeometry once per camera or geometry change, then shade as often as the lights or
/// materials change.
///   FastRenderer renderer;
///   renderer.setGeometry(traceHitBuffer(scene, w, h));
///   renderer.shadeRgba8(scene, Term::Total, pixels);   // what the lab shows
#include <cstdint>
#include <memory>
#include <vector>

#include "lightlab/fast/fast_geometry.hpp"
#include "lightlab/fast/fast_options.hpp"
#include "lightlab/fast/shading_plan.hpp"
#include "lightlab/render.hpp"

namespace lightlab::fast {

/// What the last frame did (for the benchmark and the lab's status line).
struct FrameReport {
    double planSeconds = 0;   ///< making the shading plan
    double shadeSeconds = 0;  ///< everything after the plan: culling, SIMD shading, display step, output
    std::size_t spans = 0;
    std::size_t lightSpansShaded = 0;   ///< (span, light) pairs shaded by SIMD code
    std::size_t lightSpansCulled = 0;   ///< (span, light) pairs skipped by tile culling
    std::size_t scalarPixelLights = 0;  ///< pixel-light evaluations handed to core's scalar code
    std::string simdTarget;
    unsigned threads = 1;
};

class FastRenderer {
public:
    explicit FastRenderer(FastOptions options = {});
    ~FastRenderer();
    FastRenderer(const FastRenderer&) = delete;
    FastRenderer& operator=(const FastRenderer&) = delete;

    /// Keep the hit buffer (core's scalar fallback reads it) and build its SoA view. Call again when
    /// the camera or the geometry changes; pass it with std::move to spare the copy.
    void setGeometry(HitBuffer hits);
    const HitBuffer& hits() const;
    const FastGeometry& geometry() const;

    /// Linear colours before the display step, one per pixel (background pixels get scene.background).
    void shadeLinear(const Scene&, Term, std::vector<Color>& out);
    /// 8-bit RGBA after the scene's display step (the lab's texture). Background pixels are written
    /// with the background colour; covered pixels are shaded.
    void shadeRgba8(const Scene&, Term, std::vector<std::uint8_t>& rgba);
    /// One frame of a hit buffer that is not kept (core's PixelShader): prepares it in this
    /// renderer's memory and shades it; afterwards the renderer has no geometry until setGeometry.
    void shadeLinearOnce(const Scene&, const HitBuffer&, Term, std::vector<Color>& out);

    const FastOptions& options() const { return options_; }
    void setOptions(const FastOptions&);
    const ShadingPlan& lastPlan() const;
    const FrameReport& lastFrame() const { return stats_; }

private:
    struct Impl;
    FastOptions options_;
    FrameReport stats_;
    std::unique_ptr<Impl> impl_;
};

/// One-shot convenience for a PixelShader: the fast path over a hit buffer into linear colours.
void shadeBufferFast(const Scene&, const HitBuffer&, Term, std::vector<Color>& out, const FastOptions& = {});

}  // namespace lightlab::fast
