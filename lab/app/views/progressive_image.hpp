#pragma once
/// \file progressive_image.hpp
/// One image of the lab (the 3D view, a term image, a comparison side), rendered by core and kept
/// interactive on a 2-core machine without a GPU: while the user drags, a preview at reduced
/// resolution (the scale chosen from measured time per pixel so it fits the frame budget); when
/// still, refinement to full resolution in horizontal bands, a few per frame. Deterministic callers
/// (screenshots, the state dump) call complete() to finish at full resolution first.
///
/// Shading always goes through core's renderImage (traceHitBuffer / tracePixel for the hits), with
/// the implementation chosen by preferredShadingImpl().
#include <cstdint>
#include <optional>
#include <vector>

#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"

namespace lightlab::lab {

/// Core's fastest path that is built into this program: Fast once registered, else Explained
/// (multi-threaded, slower). The one place that decides; $LIGHTLAB_LAB_IMPL=explained forces Explained.
ShadingImpl preferredShadingImpl();

struct RenderRequest {
    const Scene* scene = nullptr;
    int width = 0, height = 0;  ///< full resolution
    Term term = Term::Total;
    std::uint64_t geometryKey = 0;  ///< changes when camera or objects change (re-trace)
    std::uint64_t lightingKey = 0;  ///< changes when anything that affects shading changes
    bool falseColour = false;       ///< mark channels above 1 instead of showing the display step
    /// Who shades: nothing = preferredShadingImpl(); ShadingImpl::Student in student mode (docs/exercises.md).
    std::optional<ShadingImpl> impl;
};

class ProgressiveImage {
public:
    /// Work toward `request` for about budgetMs. `interacting`: the user is changing the scene right
    /// now (prefer a quick preview over refinement). Returns true when the pixels changed.
    bool update(const RenderRequest&, bool interacting, double budgetMs);
    /// Finish the request at full resolution now (however long it takes).
    void complete(const RenderRequest&);

    /// The pixels to show: the preview at its reduced size while previewing (the GPU scales it up,
    /// so a drag frame never touches every full-resolution pixel), else the full-resolution buffer
    /// (during refinement: refined rows on top of the upscaled preview).
    int width() const { return previewing_ ? previewWidth_ : width_; }
    int height() const { return previewing_ ? previewHeight_ : height_; }
    const std::vector<std::uint8_t>& rgba() const { return previewing_ ? previewRgba_ : rgba_; }
    /// Linear colours before the display step at full resolution; complete once refined().
    const std::vector<Color>& linear() const { return linear_; }
    /// Whether the shown pixels are the full-resolution render of the last request.
    bool refined() const { return refined_; }
    bool matches(const RenderRequest&) const;
    /// The reduction of the last preview (1 = full resolution), and the rows refined so far.
    int previewScale() const { return previewScale_; }
    int refinedRows() const { return nextRow_; }
    ShadingImpl impl() const { return impl_; }
    /// +1 whenever the pixels change (for images derived from this one, e.g. a difference image).
    std::uint64_t version() const { return version_; }
    /// Measured cost, for the status line.
    double shadeNanosecondsPerPixel() const { return shadeNsPerPixel_; }

private:
    struct Keys {
        std::uint64_t geometry = 0, lighting = 0;
        int width = 0, height = 0;
        Term term = Term::Total;
        bool falseColour = false;
        const Scene* scene = nullptr;
        std::optional<ShadingImpl> impl;
        bool operator==(const Keys&) const = default;
    };
    static Keys keysOf(const RenderRequest&);
    void resize(int width, int height);
    void renderPreview(const RenderRequest&, int scale);
    void refineRows(const RenderRequest&, int rows);
    bool fullHitsValidFor(const Keys&) const;
    void store(const RenderedImage&, const HitBuffer&, bool falseColour, int y0);
    void upscalePreview();

    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> rgba_;
    std::vector<Color> linear_;
    Keys shown_{};  // what the pixels show (maybe as a preview)
    bool refined_ = false;
    bool hasContent_ = false;
    int previewScale_ = 1;
    bool previewing_ = false;  // the shown pixels are previewRgba_
    int previewWidth_ = 0, previewHeight_ = 0;
    std::vector<std::uint8_t> previewRgba_;
    int nextRow_ = 0;     // refinement progress of shown_
    HitBuffer fullHits_;  // full-resolution hits of hitsKeys_, rows [0, tracedRows_)
    Keys hitsKeys_{};
    int tracedRows_ = 0;
    ShadingImpl impl_ = ShadingImpl::Explained;
    std::uint64_t version_ = 0;
    double shadeNsPerPixel_ = 400;  // first guesses; measured from then on
    double traceNsPerPixel_ = 60;
};

/// Marks channels above 1 (before the display step): pixels with no channel over 1 become dim gray;
/// the others show which channels exceed 1 (red: R, yellow: R and G, white: all three, ...).
void falseColourPixel(const Color& linear, bool covered, std::uint8_t* rgba);

}  // namespace lightlab::lab
