// The fast path's frame (fast_renderer.hpp): plan once, then every span on whichever worker is free:
// set up its lights (tile culling), shade it with the SIMD kernel, add what goes to core's scalar
// code, apply the display step, copy it into the image run by run (a tile inside an object the
// kernel writes into the image itself).
#include "lightlab/fast/fast_renderer.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "kernel_interface.hpp"
#include "lightlab/display.hpp"
#include "lightlab/parallel.hpp"
#include "lightlab/spectral/spectral_shading.hpp"
#include "palette_key.hpp"
#include "scalar_fallback.hpp"
#include "span_setup.hpp"
#include "worker_pool.hpp"

namespace lightlab::fast {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One worker's buffers, reused from span to span and frame to frame.
struct Scratch {
    SpanWork work;
    AlignedFloats r, g, b;
    std::vector<std::uint32_t, CacheLineAllocator<std::uint32_t>> packed;
    bool packedReady = false;    // the kernel wrote `packed` itself (else r, g, b hold the span)
    bool packedInImage = false;  // ... and straight into the image (nothing to copy)
    std::size_t shaded = 0, culled = 0, scalarPixelLights = 0;
};

/// Copies n pixels (4 bytes each) into the image: 32-byte pieces and then the rest, which the compiler
/// inlines as vector moves (a library memcpy per run of at most a tile's width costs more than the copy).
inline void copyPixels(std::uint8_t* dst, const std::uint32_t* src, std::uint32_t n) {
    for (; n >= 8; n -= 8, dst += 32, src += 8) std::memcpy(dst, src, 32);
    if (n & 4) {
        std::memcpy(dst, src, 16);
        dst += 16;
        src += 4;
    }
    if (n & 2) {
        std::memcpy(dst, src, 8);
        dst += 8;
        src += 2;
    }
    if (n & 1) std::memcpy(dst, src, 4);
}

}  // namespace

struct FastRenderer::Impl {
    HitBuffer ownHits;
    const HitBuffer* hitsInUse = &ownHits;  // ownHits, or a caller's buffer during shadeLinearOnce
    bool hasGeometry = false;
    FastGeometry geometry;
    ShadingPlan plan;
    FrameLights frameLights;  // the plan's lights in the kernel's form, once per frame
    // A scene with spectra (E34): its geometric twin is shaded, with each (light, object, term)
    // pair's colour integrated once per frame into the palette.
    Scene geometricTwin;
    std::optional<SpectralPalette> palette;
    std::optional<PaletteKey> paletteInputs;  // what `palette` was made from
    kernel::Target target;
    std::unique_ptr<WorkerPool> pool;
    std::vector<Scratch> scratch;
    std::vector<std::uint32_t> backgroundRow;  // one image row of the packed background colour

    void configure(const FastOptions& options) {
        const char* env = std::getenv("LIGHTLAB_SIMD");
        const std::string request = !options.simdTarget.empty() ? options.simdTarget : (env ? env : "");
        target = kernel::chooseTarget(request);
        const unsigned threads = options.threads != 0 ? options.threads : workerThreadCount();
        if (!pool || pool->size() != threads) pool = std::make_unique<WorkerPool>(threads);
        scratch.resize(threads);
    }

    /// Shade one span into the worker's r, g, b (linear, before the display step), or, when
    /// `display` is given and nothing is to be added after the SIMD kernel, straight into its packed
    /// RGBA (s.packedReady); a whole tile inside an object then goes into `image` itself, when the
    /// frame has one (s.packedInImage: the copy, 4 MB a frame for S1, is spared).
    void shadeSpan(const Scene& scene, const Span& span, Scratch& s, std::optional<DisplayMode> display,
                   std::uint8_t* image) {
        const std::size_t n = std::max<std::size_t>(span.paddedCount, 1);
        if (s.r.size() < n) {
            s.r.resize(n);
            s.g.resize(n);
            s.b.resize(n);
            s.packed.resize(n);
        }
        s.packedReady = s.packedInImage = false;
        const SpectralPalette* colours = palette ? &*palette : nullptr;
        setupSpan(scene, plan, frameLights, span, s.work, colours);
        if (s.work.scalarOnly) {
            s.scalarPixelLights +=
                shadeSpanScalar(scene, plan, *hitsInUse, geometry, span, s.r.data(), s.g.data(), s.b.data(), colours);
            return;
        }
        kernel::SpanJob& k = s.work.kernel;
        k.count = span.paddedCount;
        k.x = geometry.x.data() + span.begin;
        k.y = geometry.y.data() + span.begin;
        k.z = geometry.z.data() + span.begin;
        k.nx = geometry.nx.data() + span.begin;
        k.ny = geometry.ny.data() + span.begin;
        k.nz = geometry.nz.data() + span.begin;
        k.outR = s.r.data();
        k.outG = s.g.data();
        k.outB = s.b.data();
        s.packedReady = display.has_value() && s.work.scalarLights.empty();
        k.packed = s.packedReady ? s.packed.data() : nullptr;
        s.packedInImage = s.packedReady && image != nullptr && span.wholeRows;
        if (s.packedInImage) {
            k.packed = reinterpret_cast<std::uint32_t*>(image) + geometry.runs[span.firstRun].imageIndex;
            k.packedStride = std::uint32_t(geometry.width);
            k.packedRowShift = std::uint32_t(std::countr_zero(unsigned(geometry.tileSize)));
        }
        if (display) k.display = *display;
        kernel::shadeSpan(target, k);
        s.shaded += s.work.lights.size();
        s.culled += std::size_t(s.work.culled);
        s.scalarPixelLights += addScalarLights(scene, plan, *hitsInUse, geometry, span, s.work.scalarLights, s.r.data(),
                                               s.g.data(), s.b.data(), colours);
    }

    /// One frame: the plan, then on the workers `extraTasks` calls extra(t) (work that is not a span,
    /// such as writing the background) and every span, each followed by output(span, scratch).
    /// `image`: shadeRgba8's RGBA image, which whole tiles are written into directly (else nullptr).
    template <class Extra, class Output>
    void frame(const Scene& scene, Term term, const FastOptions& options, FrameReport& stats,
               std::optional<DisplayMode> display, std::uint8_t* image, std::size_t extraTasks, Extra&& extra,
               Output&& output) {
        if (!hasGeometry) throw std::logic_error("FastRenderer: no geometry (call setGeometry first)");
        if (scene.objects.empty() && geometry.coveredPixels > 0)
            throw std::invalid_argument("fast path: the hit buffer covers objects the scene does not have");
        for (const Span& span : geometry.spans)
            if (std::size_t(span.object) >= scene.objects.size())
                throw std::invalid_argument("fast path: the hit buffer refers to object " +
                                            std::to_string(span.object) + ", the scene has " +
                                            std::to_string(scene.objects.size()));
        const auto t0 = std::chrono::steady_clock::now();
        const Scene* shaded = &scene;
        if (isSpectral(scene)) {
            PaletteKey inputs = paletteKeyOf(scene);
            if (!palette || paletteInputs != inputs) {
                palette.emplace(SpectralFrame(scene));
                paletteInputs = std::move(inputs);
            }
            geometricTwin = geometricScene(scene);
            shaded = &geometricTwin;
        } else {
            palette.reset();
            paletteInputs.reset();
        }
        plan = makeShadingPlan(*shaded, term, options);
        prepareFrameLights(*shaded, plan, frameLights);
        stats.planSeconds = secondsSince(t0);
        const auto t1 = std::chrono::steady_clock::now();
        for (Scratch& s : scratch) s.shaded = s.culled = s.scalarPixelLights = 0;
        pool->run(extraTasks + geometry.spans.size(), [&](std::size_t i, unsigned worker) {
            if (i < extraTasks) return extra(i);
            const Span& span = geometry.spans[i - extraTasks];
            Scratch& s = scratch[worker];
            shadeSpan(*shaded, span, s, display, image);
            output(span, s);
        });
        stats.shadeSeconds = secondsSince(t1);
        stats.spans = geometry.spans.size();
        stats.lightSpansShaded = stats.lightSpansCulled = stats.scalarPixelLights = 0;
        for (const Scratch& s : scratch) {
            stats.lightSpansShaded += s.shaded;
            stats.lightSpansCulled += s.culled;
            stats.scalarPixelLights += s.scalarPixelLights;
        }
        stats.simdTarget = kernel::targetName(target.hwyTarget);
        stats.threads = pool->size();
    }
};

FastRenderer::FastRenderer(FastOptions options) : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
    impl_->configure(options_);
}

FastRenderer::~FastRenderer() = default;

void FastRenderer::setOptions(const FastOptions& options) {
    options_ = options;
    impl_->configure(options_);
}

void FastRenderer::setGeometry(HitBuffer hits) {
    impl_->hasGeometry = false;
    impl_->ownHits = std::move(hits);
    impl_->hitsInUse = &impl_->ownHits;
    prepareGeometry(impl_->ownHits, impl_->geometry);
    impl_->hasGeometry = true;
}

const HitBuffer& FastRenderer::hits() const { return *impl_->hitsInUse; }
const FastGeometry& FastRenderer::geometry() const { return impl_->geometry; }
const ShadingPlan& FastRenderer::lastPlan() const { return impl_->plan; }

void FastRenderer::shadeLinear(const Scene& scene, Term term, std::vector<Color>& out) {
    const FastGeometry& g = impl_->geometry;
    out.resize(std::size_t(g.width) * std::size_t(g.height));
    for (const PixelRun& run : g.backgroundRuns)
        std::fill_n(out.begin() + run.imageIndex, run.length, scene.background);
    impl_->frame(
        scene, term, options_, stats_, std::nullopt, nullptr, 0, [](std::size_t) {},
        [&](const Span& span, const Scratch& s) {
            std::uint32_t k = 0;
            for (std::uint32_t r = 0; r < span.runCount; ++r) {
                const PixelRun& run = g.runs[span.firstRun + r];
                for (std::uint32_t t = 0; t < run.length; ++t, ++k)
                    out[run.imageIndex + t] = Color(s.r[k], s.g[k], s.b[k]);
            }
        });
}

void FastRenderer::shadeRgba8(const Scene& scene, Term term, std::vector<std::uint8_t>& rgba) {
    const FastGeometry& g = impl_->geometry;
    rgba.resize(std::size_t(g.width) * std::size_t(g.height) * 4);
    // The background, as core's toRgba8 shows it (clamped, whatever the display mode).
    const Color bg = applyDisplay(DisplayMode::Clamp, scene.background);
    const std::uint8_t bgPixel[4] = {toLevel8(bg.r), toLevel8(bg.g), toLevel8(bg.b), 255};
    std::uint32_t bgPacked = 0;
    std::memcpy(&bgPacked, bgPixel, 4);
    std::uint8_t* image = rgba.data();
    // Background runs are written from a row of background pixels (one memcpy per run), on the
    // workers with the spans, in chunks of runs.
    std::vector<std::uint32_t>& row = impl_->backgroundRow;
    if (row.size() != std::size_t(g.width) || (!row.empty() && row[0] != bgPacked))
        row.assign(std::size_t(g.width), bgPacked);
    constexpr std::size_t kRunsPerTask = 256;
    const std::size_t backgroundTasks = (g.backgroundRuns.size() + kRunsPerTask - 1) / kRunsPerTask;
    auto background = [&](std::size_t task) {
        const std::size_t end = std::min(g.backgroundRuns.size(), (task + 1) * kRunsPerTask);
        for (std::size_t r = task * kRunsPerTask; r < end; ++r) {
            const PixelRun& run = g.backgroundRuns[r];
            std::memcpy(image + 4 * std::size_t(run.imageIndex), row.data(), std::size_t(run.length) * 4);
        }
    };
    impl_->frame(scene, term, options_, stats_, scene.display, image, backgroundTasks, background,
                 [&](const Span& span, Scratch& s) {
                     if (s.packedInImage) return;
                     if (!s.packedReady)
                         kernel::finishRgba8(impl_->target, s.r.data(), s.g.data(), s.b.data(), span.paddedCount,
                                             scene.display, s.packed.data());
                     std::uint32_t k = 0;
                     for (std::uint32_t r = 0; r < span.runCount; ++r) {
                         const PixelRun& run = g.runs[span.firstRun + r];
                         copyPixels(image + 4 * std::size_t(run.imageIndex), s.packed.data() + k, run.length);
                         k += run.length;
                     }
                 });
}

void FastRenderer::shadeLinearOnce(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out) {
    impl_->hasGeometry = false;
    impl_->ownHits = HitBuffer{};
    impl_->hitsInUse = &hits;
    prepareGeometry(hits, impl_->geometry);
    impl_->hasGeometry = true;
    struct Forget {  // the caller's buffer is not ours to keep
        Impl& impl;
        ~Forget() {
            impl.hasGeometry = false;
            impl.hitsInUse = &impl.ownHits;
        }
    } forget{*impl_};
    shadeLinear(scene, term, out);
}

void shadeBufferFast(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out,
                     const FastOptions& options) {
    FastRenderer renderer(options);
    renderer.shadeLinearOnce(scene, hits, term, out);
}

}  // namespace lightlab::fast
