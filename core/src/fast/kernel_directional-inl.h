// The SIMD kernel's directional lights (E4): those with a constant h (light and eye at infinity,
// E25), whose colours stay in registers across the lights, and those with a per-pixel e. Included by
// shade_kernel.cpp once per instruction set; the guard toggles with HWY_TARGET_TOGGLE as Highway's
// -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_DIRECTIONAL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_DIRECTIONAL_INL_H_
#undef LIGHTLAB_FAST_KERNEL_DIRECTIONAL_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_DIRECTIONAL_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"
#include "kernel_group-inl.h"
#include "kernel_interface.hpp"
#include "kernel_math-inl.h"
#include "kernel_terms-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// The ambient term (E10) and every directional light with a constant h for the block of normal n,
/// into r, g, b: no square root, no division. ne = n·e is read for Phong only. `power` raises the
/// specular base (a function object: the exponent is chosen once per loop or once per block).
template <SpecularModel kSpecular, class PowerOp>
HWY_INLINE void AmbientAndConstantHBlock(const SpanJob& span, VF nx, VF ny, VF nz, VF ne, const PowerOp& power, VF& r,
                                         VF& g, VF& b) {
    const DF d;
    r = hn::Set(d, span.ambient[0]);  // r_d ∘ I_a
    g = hn::Set(d, span.ambient[1]);
    b = hn::Set(d, span.ambient[2]);
    const SpanLight* lights = span.lightsOf(LightPath::DirectionalConstH);
    const std::uint32_t count = span.countOf(LightPath::DirectionalConstH);
    for (std::uint32_t k = 0; k < count; ++k) {
        const SpanLight& light = lights[k];
        const VF nl = Dot3(nx, ny, nz, light.direction);
        const MF lit = FacesLight(nl);
        if (hn::AllFalse(d, lit)) continue;  // behind the whole block
        const VF wd = hn::IfThenElseZero(lit, nl);
        r = hn::MulAdd(hn::Set(d, light.diffuseColor[0]), wd, r);
        g = hn::MulAdd(hn::Set(d, light.diffuseColor[1]), wd, g);
        b = hn::MulAdd(hn::Set(d, light.diffuseColor[2]), wd, b);
        if constexpr (kSpecular != SpecularModel::None) {
            VF base;
            if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                base = ClampCosine(Dot3(nx, ny, nz, light.h));  // h once per frame (E25)
            } else {
                base = ClampCosine(
                    ReflectedDotEye<Rounding::Fused>(nl, ne, hn::Set(d, light.lDotE)));  // e is unit at infinity
            }
            const VF ws = hn::IfThenElseZero(lit, power(base));
            r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
            g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
            b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
        }
    }
}

/// A span whose lights are all directional with a constant h: the ambient term and those lights for
/// the group, the exponent chosen once for the loop. (Writing the block out in this same loop
/// measured 10 % slower on AVX-512 than the separate output pass.)
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void AmbientAndConstantH(const SpanJob& span, const Pixels& px, Group& grp) {
    if constexpr (kSpecular == SpecularModel::Phong) EyeVectors<kApproximate>(span, px, grp);
    WithPower<kApproximate>(span.specularPowerOfCos, [&](const auto& power) {
        const DF d;
        const std::size_t N = hn::Lanes(d);
        for (std::size_t j = 0; j < px.count; j += N) {
            const VF nx = hn::Load(d, px.nx + j), ny = hn::Load(d, px.ny + j), nz = hn::Load(d, px.nz + j);
            const VF ne = kSpecular == SpecularModel::Phong ? hn::Load(d, grp.ne + j) : hn::Zero(d);
            VF r, g, b;
            AmbientAndConstantHBlock<kSpecular>(span, nx, ny, nz, ne, power, r, g, b);
            hn::Store(r, d, grp.r + j);
            hn::Store(g, d, grp.g + j);
            hn::Store(b, d, grp.b + j);
        }
    });
}

/// The start of a group that other lights follow: e and n·e (for a specular term), the ambient term
/// and the directional lights with a constant h, n loaded once per block.
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void StartGroup(const SpanJob& span, const Pixels& px, Group& grp) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const RaisePowerOp<kApproximate> raise{span.specularPowerOfCos};  // chosen per block, inlined
    for (std::size_t j = 0; j < px.count; j += N) {
        const VF nx = hn::Load(d, px.nx + j), ny = hn::Load(d, px.ny + j), nz = hn::Load(d, px.nz + j);
        VF ne = hn::Zero(d);
        if constexpr (kSpecular != SpecularModel::None) {
            VF ex, ey, ez;
            EyeAt<kApproximate>(span, px, j, ex, ey, ez);
            ne = Dot3(nx, ny, nz, ex, ey, ez);
            hn::Store(ex, d, grp.ex + j);
            hn::Store(ey, d, grp.ey + j);
            hn::Store(ez, d, grp.ez + j);
            hn::Store(ne, d, grp.ne + j);
        }
        VF r, g, b;
        AmbientAndConstantHBlock<kSpecular>(span, nx, ny, nz, ne, raise, r, g, b);
        hn::Store(r, d, grp.r + j);
        hn::Store(g, d, grp.g + j);
        hn::Store(b, d, grp.b + j);
    }
}

/// A directional light with a per-pixel e (a local viewer): for Blinn-Phong one division per pixel.
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void DirectionalLight(const SpanLight& shared, const Power& sharedPower, const Pixels& px, Group& grp) {
    // Copies the group's stores cannot alias, as in PositionalLight.
    const SpanLight light = shared;
    const Power power = sharedPower;
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    const VF lx = hn::Set(d, light.direction[0]), ly = hn::Set(d, light.direction[1]),
             lz = hn::Set(d, light.direction[2]);
    for (std::size_t j = 0; j < px.count; j += N) {
        const VF nl = Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), lx, ly, lz);
        const MF lit = FacesLight(nl);
        if (hn::AllFalse(d, lit)) continue;
        VF ws = zero;
        if constexpr (kSpecular != SpecularModel::None) {
            const VF ex = hn::Load(d, grp.ex + j), ey = hn::Load(d, grp.ey + j), ez = hn::Load(d, grp.ez + j);
            const VF ne = hn::Load(d, grp.ne + j);
            VF base;
            if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                // s = l + e; |s|² is 2 + 2 l·e for unit vectors, but summed as a squared length it
                // keeps its digits where l ≈ −e (2 + 2 l·e would cancel). Floored: l = −e is 0/0.
                const VF sx = hn::Add(lx, ex), sy = hn::Add(ly, ey), sz = hn::Add(lz, ez);
                const VF ss = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), hn::Set(d, 1e-30f));
                base = HalfwayCosineSquared(hn::Add(nl, ne), Reciprocal<kApproximate>(ss));
            } else {
                base = ClampCosine(ReflectedDotEye<Rounding::Separate>(nl, ne, Dot3(ex, ey, ez, lx, ly, lz)));
            }
            ws = hn::IfThenElseZero(lit, RaisePower<kApproximate>(base, power));
        }
        AddLight<kSpecular != SpecularModel::None>(grp, j, light, hn::IfThenElseZero(lit, nl), ws);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_DIRECTIONAL_INL_H_
