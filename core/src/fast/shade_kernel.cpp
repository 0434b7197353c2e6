// The fast path's SIMD kernels, compiled once per instruction set (Google Highway's foreach_target:
// SSE4, AVX2, AVX-512 on x86-64; NEON, SVE, SVE2 on ARM64; plain C++ everywhere) and chosen at run
// time. One call shades one span: the pixels of one object in one tile, kMaxLanes at a time.
//
// The model, per pixel and light j (E16):
//   I = r_d ∘ I_a + Σ_j f_j ∘ ( r_d max(0, n·l_j) + r_s S_j ),   f_j = I_j · att_j · spot_j (E9)
// rewritten exactly so that every positional light costs one square root and one division
// (docs/performance.md, "The algebra of the kernel"). The terms are in kernel_terms-inl.h, one
// function each; the lights in kernel_directional-inl.h and kernel_positional-inl.h; the group of
// pixels and its sums in kernel_group-inl.h; the display step and the output in kernel_output-inl.h.
//
// Structure (docs/performance.md, "How a frame is shaded"): the span is cut into groups of
// kGroupPixels pixels (a few SIMD blocks). A group's colour sums and its eye vectors live in a small
// array on the stack (always in the L1 cache), and the group is shaded light by light. A positional
// light's work over the group is split into three phases: geometry and the square root for every
// block of the group, then the division for every block, then powers and sums. A square root or
// division takes ~12–20 cycles; issued back to back for the group's blocks they keep the divider busy
// while the multiply-add units work on the other phases, and no instruction waits long in the
// scheduler. The group's colours leave the kernel once, as 8-bit RGBA where nothing else is to be
// added.
//
// This file is the one Highway compiles per target (HWY_TARGET_INCLUDE, foreach_target.h): the
// headers above are re-included for every target, and the dispatch table at the end (HWY_ONCE)
// points at each target's entry points.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shade_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernel_directional-inl.h"
#include "kernel_group-inl.h"
#include "kernel_math-inl.h"
#include "kernel_output-inl.h"
#include "kernel_positional-inl.h"
#include "kernel_terms-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

// GCC 12 stops with an internal compiler error (in its induction-variable pass, ivopts) on this
// function for SVE's scalable vectors; the pass is switched off there, for the SVE targets only.
#if HWY_ARCH_ARM_A64 && HWY_COMPILER_GCC_ACTUAL && (HWY_TARGET & (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128))
#define LIGHTLAB_NO_IVOPTS __attribute__((optimize("no-ivopts")))
#else
#define LIGHTLAB_NO_IVOPTS
#endif

/// The whole span, group by group: e, the ambient term, every light, the output.
template <SpecularModel kSpecular, bool kApproximate>
LIGHTLAB_NO_IVOPTS HWY_NOINLINE void ShadeSpanFor(const SpanJob& job) {
    // A copy the group's stores cannot alias (the eye, the ambient colour and the output pointers are
    // read per block), as the light loops copy their light (PositionalLight).
    const SpanJob span = job;
    const SpanLight* directional = span.lightsOf(LightPath::Directional);
    const SpanLight* point = span.lightsOf(LightPath::Point);
    const SpanLight* spot = span.lightsOf(LightPath::Spot);
    const int directionals = int(span.countOf(LightPath::Directional));
    const int points = int(span.countOf(LightPath::Point)), spots = int(span.countOf(LightPath::Spot));
    // Blinn-Phong with a per-pixel h raises (n·h)²; the others raise the cosine itself.
    const Power power = kSpecular == SpecularModel::BlinnPhong ? span.specularPowerOfSquare : span.specularPowerOfCos;
    Group grp;
    LightStage sa, sb;
    for (std::size_t g0 = 0; g0 < span.count; g0 += kGroupPixels) {
        const Pixels px{span.x + g0,
                        span.y + g0,
                        span.z + g0,
                        span.nx + g0,
                        span.ny + g0,
                        span.nz + g0,
                        std::min<std::size_t>(kGroupPixels, span.count - g0)};
        if (directionals + points + spots == 0) {
            // Only directional lights with a constant h: one pass, written out at once.
            AmbientAndConstantH<kSpecular, kApproximate>(span, px, grp);
            StoreGroup(span, px, grp, g0);
            continue;
        }
        StartGroup<kSpecular, kApproximate>(span, px, grp);
        for (int k = 0; k < directionals; ++k)
            DirectionalLight<kSpecular, kApproximate>(directional[k], power, px, grp);
        PositionalLights<kSpecular, kApproximate>(point, points, spot, spots, power, px, grp, sa, sb);
        StoreGroup(span, px, grp, g0);
    }
}

#undef LIGHTLAB_NO_IVOPTS

void ShadeSpan(const SpanJob& span) {
    const bool approximate = span.rsqrtNewton;
    switch (span.specular) {
        case SpecularModel::None:
            return approximate ? ShadeSpanFor<SpecularModel::None, true>(span)
                               : ShadeSpanFor<SpecularModel::None, false>(span);
        case SpecularModel::Phong:
            return approximate ? ShadeSpanFor<SpecularModel::Phong, true>(span)
                               : ShadeSpanFor<SpecularModel::Phong, false>(span);
        case SpecularModel::BlinnPhong:
            return approximate ? ShadeSpanFor<SpecularModel::BlinnPhong, true>(span)
                               : ShadeSpanFor<SpecularModel::BlinnPhong, false>(span);
    }
}

/// Linear RGB → packed RGBA after the display step (spans whose colours got core's scalar lights).
void FinishRgba8(const float* r, const float* g, const float* b, std::uint32_t count, DisplayMode display,
                 std::uint32_t* packed) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t i = 0; i < count; i += N)
        hn::StoreU(PackRgba8(hn::Load(d, r + i), hn::Load(d, g + i), hn::Load(d, b + i), display),
                   hn::RebindToUnsigned<DF>(), packed + i);
}

void EvaluatePower(const Power& power, const float* x, std::uint32_t count, float* out) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t i = 0; i < count; i += N) hn::StoreU(RaisePower<false>(hn::LoadU(d, x + i), power), d, out + i);
}

int FloatLanes() { return int(hn::Lanes(DF())); }

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
// Run-time dispatch. Highway's HWY_DYNAMIC_DISPATCH always takes the best target; the benchmark and
// the tests also need a chosen one (AVX2 on an AVX-512 machine), so the table is explicit: one entry
// per instruction set Highway can compile, nullptr where it did not, ordered best first (Highway's
// target bits grow as targets get narrower).
#include <cstdlib>

#include "lightlab/errors.hpp"

namespace lightlab::fast::kernel {

namespace {

struct Entry {
    std::int64_t target;
    void (*shade)(const SpanJob&);
    void (*finish)(const float*, const float*, const float*, std::uint32_t, DisplayMode, std::uint32_t*);
    void (*power)(const Power&, const float*, std::uint32_t, float*);
    int (*lanes)();
};

#if HWY_TARGETS & HWY_EMU128
constexpr std::int64_t kFallbackTarget = HWY_EMU128;
#elif HWY_TARGETS & HWY_SCALAR
constexpr std::int64_t kFallbackTarget = HWY_SCALAR;
#else
constexpr std::int64_t kFallbackTarget = HWY_STATIC_TARGET;
#endif

#define LIGHTLAB_KERNEL_ENTRY(TARGET, CHOOSE) \
    Entry { TARGET, CHOOSE(ShadeSpan), CHOOSE(FinishRgba8), CHOOSE(EvaluatePower), CHOOSE(FloatLanes) }

const Entry kEntries[] = {
    LIGHTLAB_KERNEL_ENTRY(HWY_AVX3_DL, HWY_CHOOSE_AVX3_DL),
    LIGHTLAB_KERNEL_ENTRY(HWY_AVX3, HWY_CHOOSE_AVX3),
    LIGHTLAB_KERNEL_ENTRY(HWY_AVX2, HWY_CHOOSE_AVX2),
    LIGHTLAB_KERNEL_ENTRY(HWY_SSE4, HWY_CHOOSE_SSE4),
    LIGHTLAB_KERNEL_ENTRY(HWY_SSSE3, HWY_CHOOSE_SSSE3),
    LIGHTLAB_KERNEL_ENTRY(HWY_SVE2_128, HWY_CHOOSE_SVE2_128),
    LIGHTLAB_KERNEL_ENTRY(HWY_SVE_256, HWY_CHOOSE_SVE_256),
    LIGHTLAB_KERNEL_ENTRY(HWY_SVE2, HWY_CHOOSE_SVE2),
    LIGHTLAB_KERNEL_ENTRY(HWY_SVE, HWY_CHOOSE_SVE),
    LIGHTLAB_KERNEL_ENTRY(HWY_NEON, HWY_CHOOSE_NEON),
    LIGHTLAB_KERNEL_ENTRY(kFallbackTarget, HWY_CHOOSE_FALLBACK),
};
#undef LIGHTLAB_KERNEL_ENTRY
constexpr int kFallbackIndex = int(sizeof(kEntries) / sizeof(kEntries[0])) - 1;

bool usable(int index) {
    const Entry& e = kEntries[index];
    if (e.shade == nullptr) return false;
    return index == kFallbackIndex || (hwy::SupportedTargets() & e.target) != 0;
}

const Entry& entry(const Target& t) { return kEntries[t.index >= 0 ? t.index : kFallbackIndex]; }

}  // namespace

Target chooseTarget(std::int64_t cap) {
    for (int i = 0; i < kFallbackIndex; ++i) {
        // A cap admits itself and every narrower target (a larger bit).
        if (cap != 0 && kEntries[i].target < cap) continue;
        if (usable(i)) return Target{kEntries[i].target, i};
    }
    return Target{kEntries[kFallbackIndex].target, kFallbackIndex};
}

Target chooseTarget(const std::string& capName) {
    if (capName.empty() || capName == "best") return chooseTarget(std::int64_t(0));
    for (int shift = 0; shift <= 62; ++shift) {
        const std::int64_t bit = std::int64_t(1) << shift;
        if (targetName(bit) == capName) return chooseTarget(bit);
    }
    std::string known;
    for (int i = 0; i <= kFallbackIndex; ++i) {
        if (!usable(i)) continue;
        if (!known.empty()) known += ", ";
        known += targetName(kEntries[i].target);
    }
    throw InputError(
        "options", "simd target",
        std::string("'").append(capName).append("' is not an instruction set, expected best or one of ").append(known));
}

std::int64_t supportedTargetsMask() {
    std::int64_t mask = 0;
    for (int i = 0; i <= kFallbackIndex; ++i)
        if (usable(i)) mask |= kEntries[i].target;
    return mask;
}

std::string targetName(std::int64_t hwyTarget) {
    std::string name = hwy::TargetName(hwyTarget);
    for (char& c : name) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return name;
}

int floatLanes(const Target& t) { return entry(t).lanes(); }

void shadeSpan(const Target& t, const SpanJob& span) { entry(t).shade(span); }

void finishRgba8(const Target& t, const float* r, const float* g, const float* b, std::uint32_t count,
                 DisplayMode display, std::uint32_t* packed) {
    entry(t).finish(r, g, b, count, display, packed);
}

void evaluatePower(const Target& t, const Power& power, const float* x, std::uint32_t count, float* out) {
    entry(t).power(power, x, count, out);
}

}  // namespace lightlab::fast::kernel
#endif  // HWY_ONCE
