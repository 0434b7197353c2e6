// The SIMD kernel's point and spot lights (E3, E6, E7): per group and light three phases, geometry
// and the square root, then the one division, then powers and sums (docs/performance.md, "The
// algebra of the kernel" and "Phases"). Included by shade_kernel.cpp once per instruction set; the
// guard toggles with HWY_TARGET_TOGGLE as Highway's -inl.h convention requires.
#if defined(LIGHTLAB_FAST_KERNEL_POSITIONAL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_FAST_KERNEL_POSITIONAL_INL_H_
#undef LIGHTLAB_FAST_KERNEL_POSITIONAL_INL_H_
#else
#define LIGHTLAB_FAST_KERNEL_POSITIONAL_INL_H_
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

/// What the phases of one positional light hand on, per pixel of the group.
struct LightStage {
    HWY_ALIGN float nL[kGroupPixels];    // n·L, 0 where the pixel is not lit
    HWY_ALIGN float d2[kGroupPixels];    // |L|²
    HWY_ALIGN float dist[kGroupPixels];  // d
    HWY_ALIGN float Lx[kGroupPixels], Ly[kGroupPixels],
        Lz[kGroupPixels];                       // L (handed on: a store is cheaper than a subtraction)
    HWY_ALIGN float minusAxisL[kGroupPixels];   // spot: −axis·L = cos α · d
    HWY_ALIGN float attOverDist[kGroupPixels];  // att / d
    HWY_ALIGN float base[kGroupPixels];         // (n·h)² (Blinn-Phong) or r·e (Phong), clamped
    HWY_ALIGN float cosAlpha[kGroupPixels];     // spot: cos α, clamped
    bool active[kGroupPixels];                  // per block: some pixel is lit (else the block is skipped)
};

/// Phase 1 of a point or spot light: L = p − x and d = |L| (E3, l = L/d is never formed), n·L, the
/// lit mask (n·L > 0 (E2), inside the cone (E7)). A block in which no pixel is lit skips the other phases (the model gives it 0): the
/// tile culling's test, per SIMD block, where the tile as a whole could not be skipped. Returns
/// whether any block is lit.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE bool LightGeometry(const SpanLight& light, const Pixels& px, LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF Px = hn::Set(d, light.position[0]), Py = hn::Set(d, light.position[1]), Pz = hn::Set(d, light.position[2]);
    const bool cone = kSpot && light.coneTest;
    bool any = false;
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        const VF Lx = hn::Sub(Px, hn::Load(d, px.x + j));
        const VF Ly = hn::Sub(Py, hn::Load(d, px.y + j));
        const VF Lz = hn::Sub(Pz, hn::Load(d, px.z + j));
        const VF d2 = Dot3(Lx, Ly, Lz, Lx, Ly, Lz);
        const VF nL = Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), Lx, Ly, Lz);
        MF lit = FacesLight(nL);
        if constexpr (kSpot) {
            const VF minusAxisL = hn::Neg(Dot3(Lx, Ly, Lz, light.axis));  // cos α · d
            if (cone) lit = hn::And(lit, InsideCone(light, minusAxisL, d2));
            hn::Store(minusAxisL, d, st.minusAxisL + j);
        }
        const bool active = !hn::AllFalse(d, lit);
        st.active[blk] = active;
        any |= active;
        if (!active) continue;
        hn::Store(hn::IfThenElseZero(lit, nL), d, st.nL + j);
        hn::Store(d2, d, st.d2 + j);
        if constexpr (kSpecular != SpecularModel::None) {
            hn::Store(Lx, d, st.Lx + j);
            hn::Store(Ly, d, st.Ly + j);
            hn::Store(Lz, d, st.Lz + j);
        }
        hn::Store(SquareRoot<kApproximate>(d2), d, st.dist + j);
    }
    return any;
}

/// Phase 2 of a point or spot light at the block j, in two halves around its one division.
/// The first half gives the denominators: A = d · den (den = kc + kl d + kq d², att = 1/den, E6) and,
/// for Blinn-Phong, B = |L + d e|² = d² |l + e|² (E14); X is what is divided by: A·B, or A. Then
/// att · n·l = n·L / A and att / d = B / X (att · n·l = n·L / (d den) since n·l = n·L / d).
/// (Out-parameters, not a struct: SVE vectors cannot be members.)
template <SpecularModel kSpecular>
HWY_INLINE void LightDenominators(const SpanLight& light, const Group& grp, const LightStage& st, std::size_t j,
                                  VF& dist, VF& den, VF& A, VF& B, VF& X) {
    const DF d;
    dist = hn::Load(d, st.dist + j);
    den = hn::Set(d, 1.0f);
    if (light.attenuated) {
        den = AttenuationDenominator(light, dist, hn::Load(d, st.d2 + j));
        A = hn::Mul(dist, den);
    } else {
        A = dist;
    }
    if constexpr (kSpecular == SpecularModel::BlinnPhong) {
        // d² |l + e|² = |L + d e|² (= 2 d (d + L·e), which cancels where l ≈ −e; the sum keeps
        // its digits), floored: l = −e has no half vector (core's halfVector then takes n·h → 1,
        // which the clamp to 1 gives).
        const VF sx = hn::MulAdd(dist, hn::Load(d, grp.ex + j), hn::Load(d, st.Lx + j));
        const VF sy = hn::MulAdd(dist, hn::Load(d, grp.ey + j), hn::Load(d, st.Ly + j));
        const VF sz = hn::MulAdd(dist, hn::Load(d, grp.ez + j), hn::Load(d, st.Lz + j));
        B = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), hn::Set(d, 1e-20f));
        X = hn::Mul(A, B);  // one division for both denominators
    } else {
        B = A;
        X = A;
    }
}

/// The second half, given inv = 1/X: att / d, and what needs it: (n·h)² (E15) or r·e (E13), and
/// cos α = −axis·L / d (E7), where 1/d = (att/d) · den.
template <SpecularModel kSpecular, bool kSpot>
HWY_INLINE void FinishLightTerms(const SpanLight& light, const Group& grp, LightStage& st, std::size_t j, VF dist,
                                 VF den, VF A, VF B, VF inv) {
    const DF d;
    const VF nL = hn::Load(d, st.nL + j);  // = n·L where lit; where not, phase 3 masks the sums
    const bool attenuated = light.attenuated;
    VF attOverDist;
    if constexpr (kSpecular == SpecularModel::BlinnPhong) {
        attOverDist = hn::Mul(inv, B);
        // n·(L + d e) = d (n·l + n·e), and 1/|L + d e|² = inv · A.
        hn::Store(HalfwayCosineSquared(hn::MulAdd(hn::Load(d, grp.ne + j), dist, nL), hn::Mul(inv, A)), d, st.base + j);
    } else if constexpr (kSpecular == SpecularModel::Phong) {
        attOverDist = inv;
        const VF invDist = attenuated ? hn::Mul(attOverDist, den) : attOverDist;  // 1/d
        const VF Le = Dot3(hn::Load(d, st.Lx + j), hn::Load(d, st.Ly + j), hn::Load(d, st.Lz + j),
                           hn::Load(d, grp.ex + j), hn::Load(d, grp.ey + j), hn::Load(d, grp.ez + j));
        const VF re = hn::Mul(ReflectedDotEye<Rounding::Separate>(nL, hn::Load(d, grp.ne + j), Le),
                              invDist);  // (2 n·L n·e − L·e) / d
        hn::Store(ClampCosine(re), d, st.base + j);
    } else {
        attOverDist = inv;
    }
    if constexpr (kSpot) {
        const VF invDist = attenuated ? hn::Mul(attOverDist, den) : attOverDist;  // 1/d
        hn::Store(ClampCosine(hn::Mul(hn::Load(d, st.minusAxisL + j), invDist)), d, st.cosAlpha + j);
    }
    hn::Store(attOverDist, d, st.attOverDist + j);
}

/// Phase 2 of one light: one division per pixel.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void LightTerms(const SpanLight& light, const Pixels& px, const Group& grp, LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!st.active[blk]) continue;
        VF dist, den, A, B, X;
        LightDenominators<kSpecular>(light, grp, st, j, dist, den, A, B, X);
        FinishLightTerms<kSpecular, kSpot>(light, grp, st, j, dist, den, A, B, Reciprocal<kApproximate>(X));
    }
}

/// Phase 2 of two lights at once, with one division for both where both light the block:
/// 1/Xa = Xb / (Xa Xb) and 1/Xb = Xa / (Xa Xb) (two more roundings, ~1 ULP). Where the product
/// leaves float's normal range (a light very near or very far), the block takes two divisions.
template <SpecularModel kSpecular, bool kApproximate, bool kSpotA, bool kSpotB>
HWY_INLINE void PairedLightTerms(const SpanLight& a, const SpanLight& b, const Pixels& px, const Group& grp,
                                 LightStage& sa, LightStage& sb) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF lowest = hn::Set(d, 1e-36f), highest = hn::Set(d, 1e36f);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!sa.active[blk]) {
            if (!sb.active[blk]) continue;
            VF distB, denB, AB, BB, XB;
            LightDenominators<kSpecular>(b, grp, sb, j, distB, denB, AB, BB, XB);
            FinishLightTerms<kSpecular, kSpotB>(b, grp, sb, j, distB, denB, AB, BB, Reciprocal<kApproximate>(XB));
            continue;
        }
        VF distA, denA, AA, BA, XA;
        LightDenominators<kSpecular>(a, grp, sa, j, distA, denA, AA, BA, XA);
        if (!sb.active[blk]) {
            FinishLightTerms<kSpecular, kSpotA>(a, grp, sa, j, distA, denA, AA, BA, Reciprocal<kApproximate>(XA));
            continue;
        }
        VF distB, denB, AB, BB, XB;
        LightDenominators<kSpecular>(b, grp, sb, j, distB, denB, AB, BB, XB);
        const VF product = hn::Mul(XA, XB);
        VF invA, invB;
        if (HWY_LIKELY(hn::AllTrue(d, hn::And(hn::Gt(product, lowest), hn::Lt(product, highest))))) {
            const VF inv = Reciprocal<kApproximate>(product);
            invA = hn::Mul(inv, XB);
            invB = hn::Mul(inv, XA);
        } else {
            invA = Reciprocal<kApproximate>(XA);
            invB = Reciprocal<kApproximate>(XB);
        }
        FinishLightTerms<kSpecular, kSpotA>(a, grp, sa, j, distA, denA, AA, BA, invA);
        FinishLightTerms<kSpecular, kSpotB>(b, grp, sb, j, distB, denB, AB, BB, invB);
    }
}

/// Phase 3 of a point or spot light: the spot factor cos^n α (E7), the specular power (E17), what the
/// light delivers per unit of I, att · cos^n α (E9), and the sums (E11, E16).
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void LightSums(const SpanLight& light, const Power& specularPower, const Pixels& px, Group& grp,
                          LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    if constexpr (kSpot) {
        const Power spotPower = light.spotPower;  // passed on by address: the copy keeps `light` unescaped
        RaiseAll<kApproximate>(spotPower, st.cosAlpha, st.active, px.count);
    }
    if constexpr (kSpecular != SpecularModel::None) RaiseAll<kApproximate>(specularPower, st.base, st.active, px.count);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!st.active[blk]) continue;
        const VF nL = hn::Load(d, st.nL + j);
        const MF lit = FacesLight(nL);
        VF delivered = hn::Load(d, st.attOverDist + j);  // f / (I d)
        if constexpr (kSpot) delivered = hn::Mul(delivered, hn::Load(d, st.cosAlpha + j));
        VF ws = zero;
        if constexpr (kSpecular != SpecularModel::None)
            ws = hn::IfThenElseZero(lit,
                                    hn::Mul(hn::Load(d, st.base + j), hn::Mul(delivered, hn::Load(d, st.dist + j))));
        // Masked: where not lit, d may be 0 and the factors infinite.
        AddLight<kSpecular != SpecularModel::None>(grp, j, light, hn::IfThenElseZero(lit, hn::Mul(nL, delivered)), ws);
    }
}

/// A point or spot light over the group, in three phases: one square root and one division per pixel.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void PositionalLight(const SpanLight& shared, const Power& specularPower, const Pixels& px, Group& grp,
                                LightStage& st) {
    // The phases store floats into the group's arrays, and the compiler cannot tell those stores from
    // the light's float fields in the span's array: it would load every field again after each store.
    // A local copy whose address does not escape keeps them in registers.
    const SpanLight light = shared;
    if (!LightGeometry<kSpecular, kApproximate, kSpot>(light, px, st)) return;
    LightTerms<kSpecular, kApproximate, kSpot>(light, px, grp, st);
    LightSums<kSpecular, kApproximate, kSpot>(light, specularPower, px, grp, st);
}

/// Two point or spot lights over the group: phase 1 of both, their divisions shared, phase 3 of
/// both. The square roots cannot be shared; the division for two costs one and three products.
template <SpecularModel kSpecular, bool kApproximate, bool kSpotA, bool kSpotB>
HWY_INLINE void PositionalPair(const SpanLight& sharedA, const SpanLight& sharedB, const Power& specularPower,
                               const Pixels& px, Group& grp, LightStage& sa, LightStage& sb) {
    const SpanLight a = sharedA, b = sharedB;  // copies, as in PositionalLight
    const bool anyA = LightGeometry<kSpecular, kApproximate, kSpotA>(a, px, sa);
    const bool anyB = LightGeometry<kSpecular, kApproximate, kSpotB>(b, px, sb);
    if (!anyA && !anyB) return;
    PairedLightTerms<kSpecular, kApproximate, kSpotA, kSpotB>(a, b, px, grp, sa, sb);
    if (anyA) LightSums<kSpecular, kApproximate, kSpotA>(a, specularPower, px, grp, sa);
    if (anyB) LightSums<kSpecular, kApproximate, kSpotB>(b, specularPower, px, grp, sb);
}

/// Every point and spot light of the span (points first, then spots). Without a specular term a
/// light's stages 1 and 2 have few multiply-adds beside their square root and division, so the
/// divider bounds them: there the lights go two at a time, one division for both (measured on
/// S1-matte, AVX-512: 7–10 % faster). With a specular term the multiply-adds bound every phase and
/// the pairing's three products made S1 5 % slower, so each light divides on its own.
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void PositionalLights(const SpanLight* point, int points, const SpanLight* spot, int spots,
                                 const Power& power, const Pixels& px, Group& grp, LightStage& sa, LightStage& sb) {
    if constexpr (kSpecular != SpecularModel::None) {
        for (int k = 0; k < points; ++k) PositionalLight<kSpecular, kApproximate, false>(point[k], power, px, grp, sa);
        for (int k = 0; k < spots; ++k) PositionalLight<kSpecular, kApproximate, true>(spot[k], power, px, grp, sa);
    } else {
        int k = 0;
        for (; k + 1 < points; k += 2)
            PositionalPair<kSpecular, kApproximate, false, false>(point[k], point[k + 1], power, px, grp, sa, sb);
        int s = 0;
        if (k < points) {
            if (spots > 0) {
                PositionalPair<kSpecular, kApproximate, false, true>(point[k], spot[0], power, px, grp, sa, sb);
                s = 1;
            } else {
                PositionalLight<kSpecular, kApproximate, false>(point[k], power, px, grp, sa);
            }
        }
        for (; s + 1 < spots; s += 2)
            PositionalPair<kSpecular, kApproximate, true, true>(spot[s], spot[s + 1], power, px, grp, sa, sb);
        if (s < spots) PositionalLight<kSpecular, kApproximate, true>(spot[s], power, px, grp, sa);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::fast::kernel
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_FAST_KERNEL_POSITIONAL_INL_H_
