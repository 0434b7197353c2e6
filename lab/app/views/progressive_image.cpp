#include "app/views/progressive_image.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "lightlab/display.hpp"
#include "lightlab/parallel.hpp"

namespace lightlab::lab {

ShadingImpl preferredShadingImpl() {
    // $LIGHTLAB_LAB_IMPL=explained forces the explained path (to compare speeds; docs/lab.md).
    static const bool forceExplained = [] {
        const char* v = std::getenv("LIGHTLAB_LAB_IMPL");
        return v && std::string_view(v) == "explained";
    }();
    if (forceExplained) return ShadingImpl::Explained;
    return hasPixelShader(ShadingImpl::Fast) ? ShadingImpl::Fast : ShadingImpl::Explained;
}

namespace {
using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
/// Exponential moving average of a measured cost.
void learn(double& estimate, double measured) {
    if (std::isfinite(measured) && measured > 0) estimate = 0.6 * estimate + 0.4 * measured;
}
}  // namespace

void falseColourPixel(const Color& c, bool covered, std::uint8_t* out) {
    if (!covered) {
        out[0] = out[1] = out[2] = 0;
        out[3] = 255;
        return;
    }
    const auto over = channelsOverRange(c);
    if (over[0] || over[1] || over[2]) {
        out[0] = over[0] ? 255 : 0;
        out[1] = over[1] ? 255 : 0;
        out[2] = over[2] ? 255 : 0;
    } else {
        const Color shown = applyDisplay(DisplayMode::Clamp, c);
        const std::uint8_t gray = toLevel8(0.5 * (0.2126 * shown.r + 0.7152 * shown.g + 0.0722 * shown.b));
        out[0] = out[1] = out[2] = gray;
    }
    out[3] = 255;
}

ProgressiveImage::Keys ProgressiveImage::keysOf(const RenderRequest& r) {
    return {r.geometryKey, r.lightingKey, r.width, r.height, r.term, r.falseColour, r.scene, r.impl};
}

bool ProgressiveImage::matches(const RenderRequest& r) const { return hasContent_ && shown_ == keysOf(r); }

void ProgressiveImage::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    width_ = width;
    height_ = height;
    rgba_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    linear_.assign(std::size_t(width) * std::size_t(height), Color{});
    hasContent_ = false;
}

bool ProgressiveImage::fullHitsValidFor(const Keys& k) const {
    return hitsKeys_.geometry == k.geometry && hitsKeys_.width == k.width && hitsKeys_.height == k.height &&
           hitsKeys_.scene == k.scene && fullHits_.width == k.width && fullHits_.height == k.height;
}

void ProgressiveImage::store(const RenderedImage& image, const HitBuffer& hits, bool falseColour, int y0) {
    // A band (or the whole image) at full resolution: rows y0 .. y0 + image.height.
    for (int y = 0; y < image.height; ++y) {
        const std::size_t src = std::size_t(y) * std::size_t(image.width);
        const std::size_t dst = std::size_t(y0 + y) * std::size_t(width_);
        for (int x = 0; x < image.width; ++x) {
            linear_[dst + std::size_t(x)] = image.linear[src + std::size_t(x)];
            std::uint8_t* out = &rgba_[4 * (dst + std::size_t(x))];
            if (falseColour)
                falseColourPixel(image.linear[src + std::size_t(x)], hits.pixels[src + std::size_t(x)].hit(), out);
            else
                std::copy_n(&image.rgba8[4 * (src + std::size_t(x))], 4, out);
        }
    }
}

void ProgressiveImage::renderPreview(const RenderRequest& req, int scale) {
    const Keys keys = keysOf(req);
    const int pw = std::max(1, (req.width + scale - 1) / scale), ph = std::max(1, (req.height + scale - 1) / scale);
    HitBuffer hits;
    const auto start = Clock::now();
    if (fullHitsValidFor(keys) && tracedRows_ == req.height) {
        // Lighting changed only: sample the full-resolution hits instead of tracing again.
        hits.width = pw;
        hits.height = ph;
        hits.pixels.resize(std::size_t(pw) * std::size_t(ph));
        for (int y = 0; y < ph; ++y)
            for (int x = 0; x < pw; ++x)
                hits.pixels[std::size_t(y) * std::size_t(pw) + std::size_t(x)] = fullHits_.at(
                    std::min(req.width - 1, x * scale + scale / 2), std::min(req.height - 1, y * scale + scale / 2));
    } else {
        hits = traceHitBuffer(*req.scene, pw, ph);
        learn(traceNsPerPixel_, millisecondsSince(start) * 1e6 / (double(pw) * ph));
    }
    const auto shadeStart = Clock::now();
    impl_ = req.impl.value_or(preferredShadingImpl());
    const RenderedImage image = renderImage(*req.scene, hits, req.term, impl_);
    learn(shadeNsPerPixel_, millisecondsSince(shadeStart) * 1e6 / (double(pw) * ph));
    previewWidth_ = pw;
    previewHeight_ = ph;
    previewRgba_.resize(std::size_t(pw) * std::size_t(ph) * 4);
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        if (req.falseColour)
            falseColourPixel(image.linear[i], hits.pixels[i].hit(), &previewRgba_[4 * i]);
        else
            std::copy_n(&image.rgba8[4 * i], 4, &previewRgba_[4 * i]);
    }
    previewing_ = true;
    previewScale_ = scale;
}

void ProgressiveImage::upscalePreview() {
    // Once, when refinement starts: the preview, nearest-neighbour, under the rows still to come.
    for (int y = 0; y < height_; ++y) {
        const int sy = std::min(previewHeight_ - 1, y / previewScale_);
        for (int x = 0; x < width_; ++x) {
            const int sx = std::min(previewWidth_ - 1, x / previewScale_);
            std::copy_n(&previewRgba_[4 * (std::size_t(sy) * std::size_t(previewWidth_) + std::size_t(sx))], 4,
                        &rgba_[4 * (std::size_t(y) * std::size_t(width_) + std::size_t(x))]);
        }
    }
    previewing_ = false;
}

void ProgressiveImage::refineRows(const RenderRequest& req, int rows) {
    if (previewing_) {
        if (nextRow_ == 0 && rows >= req.height)
            previewing_ = false;  // every row is new: nothing to keep
        else
            upscalePreview();
    }
    const Keys keys = keysOf(req);
    if (!fullHitsValidFor(keys)) {
        fullHits_.width = req.width;
        fullHits_.height = req.height;
        fullHits_.pixels.assign(std::size_t(req.width) * std::size_t(req.height), PixelHit{});
        hitsKeys_ = keys;
        tracedRows_ = 0;
    }
    const int y0 = nextRow_, y1 = std::min(req.height, nextRow_ + rows);
    if (y1 <= y0) return;
    if (tracedRows_ < y1) {
        const auto start = Clock::now();
        const int t0 = tracedRows_;
        // The same per-pixel rays as traceHitBuffer (core's tracePixel), for one band of rows, all cores.
        parallelFor(std::size_t(y1 - t0), 4, [&](std::size_t r0, std::size_t r1) {
            for (std::size_t r = r0; r < r1; ++r) {
                const int y = t0 + int(r);
                for (int x = 0; x < req.width; ++x)
                    fullHits_.pixels[std::size_t(y) * std::size_t(req.width) + std::size_t(x)] =
                        tracePixel(*req.scene, x, y, req.width, req.height);
            }
        });
        tracedRows_ = y1;
        learn(traceNsPerPixel_, millisecondsSince(start) * 1e6 / (double(req.width) * (y1 - t0)));
    }
    HitBuffer band;
    band.width = req.width;
    band.height = y1 - y0;
    band.pixels.assign(fullHits_.pixels.begin() + std::ptrdiff_t(y0) * req.width,
                       fullHits_.pixels.begin() + std::ptrdiff_t(y1) * req.width);
    const auto start = Clock::now();
    impl_ = req.impl.value_or(preferredShadingImpl());
    const RenderedImage image = renderImage(*req.scene, band, req.term, impl_);
    learn(shadeNsPerPixel_, millisecondsSince(start) * 1e6 / (double(req.width) * band.height));
    store(image, band, req.falseColour, y0);
    nextRow_ = y1;
}

bool ProgressiveImage::update(const RenderRequest& req, bool interacting, double budgetMs) {
    if (!req.scene || req.width <= 0 || req.height <= 0) return false;
    const Keys target = keysOf(req);
    if (hasContent_ && shown_ == target && refined_) return false;
    resize(req.width, req.height);
    const double pixels = double(req.width) * req.height;
    const bool needTrace = !(fullHitsValidFor(target) && tracedRows_ == req.height);
    const double fullMs = pixels * (shadeNsPerPixel_ + (needTrace ? traceNsPerPixel_ : 0)) * 1e-6;

    if (!hasContent_ || !(shown_ == target)) {
        // New content is needed now. A full render when it fits the budget, else a preview.
        if (!interacting && fullMs <= budgetMs) {
            nextRow_ = 0;
            shown_ = target;
            refineRows(req, req.height);
            refined_ = true;
            previewScale_ = 1;
        } else {
            const int scale = std::clamp(int(std::ceil(std::sqrt(fullMs / std::max(1.0, budgetMs)))), 2, 16);
            renderPreview(req, scale);
            shown_ = target;
            refined_ = false;
            nextRow_ = 0;
        }
        hasContent_ = true;
        ++version_;
        return true;
    }
    if (interacting) return false;  // keep the preview while the user is still moving things
    // Refine a band of rows that fits the budget.
    const double rowMs = req.width * (shadeNsPerPixel_ + (tracedRows_ > nextRow_ ? 0 : traceNsPerPixel_)) * 1e-6;
    const int rows = std::clamp(int(budgetMs / std::max(1e-6, rowMs)), 4, req.height);
    refineRows(req, rows);
    if (nextRow_ >= req.height) {
        refined_ = true;
        previewScale_ = 1;
    }
    ++version_;
    return true;
}

void ProgressiveImage::complete(const RenderRequest& req) {
    if (!req.scene || req.width <= 0 || req.height <= 0) return;
    const Keys target = keysOf(req);
    if (hasContent_ && shown_ == target && refined_) return;
    resize(req.width, req.height);
    if (!(shown_ == target) || !hasContent_) nextRow_ = 0;
    shown_ = target;
    hasContent_ = true;
    refineRows(req, req.height - nextRow_);
    refined_ = true;
    previewScale_ = 1;
    ++version_;
}

}  // namespace lightlab::lab
