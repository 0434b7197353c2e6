// The fast path's SIMD kernels, compiled once per instruction set (Google Highway's foreach_target:
// SSE4, AVX2, AVX-512 on x86-64; NEON, SVE, SVE2 on ARM64; plain C++ everywhere) and chosen at run
// time. One call shades one span: the pixels of one object in one tile, kMaxLanes at a time.
//
// The model (DESIGN section 1), per pixel and light j:
//   I = r_d ∘ I_a + Σ_j f_j ∘ ( r_d max(0, n·l_j) + r_s S_j ),   f_j = I_j · att_j · spot_j
// rewritten exactly so that every positional light costs one square root and one division:
//   L = p_j − x, d = |L|, den = kc + kl d + kq d²           (att = 1/den)
//   n·l = n·L / d,  att · n·l = n·L / (d · den)             (one reciprocal ...)
//   Blinn-Phong, with h·h = 2 + 2 l·e for unit l, e and n·h taken from n·l + n·e before normalising:
//     (n·h)² = (n·L + (n·e) d)² / |L + d e|²               (... of the product of both denominators)
//   Phong: r·e = 2 (n·l)(n·e) − l·e                        (no r vector)
//   spot: cos α = −axis·L / d, inside when −axis·L ≥ cos Θ · d (no division for the test)
// Powers with integer exponents go by repeated squaring; (n·h)^q = ((n·h)²)^(q/2).
// Without a specular term two lights share their division: 1/Xa = Xb / (Xa Xb), 1/Xb = Xa / (Xa Xb).
//
// Structure (docs/performance.md, "How a frame is shaded"): the span is cut into groups of
// kGroupPixels pixels (a few SIMD blocks). A group's colour sums and its eye vectors live in a small
// array on the stack (always in the L1 cache), and the group is shaded light by light. A positional
// light's work over the group is split into three phases (the lecture's hint: "split the light loop
// into phases so that independent work overlaps"): geometry and the square root for every block of
// the group, then the division for every block, then powers and sums. A square root or division
// takes ~12–20 cycles; issued back to back for the group's blocks they keep the divider busy while
// the multiply-add units work on the other phases, and no instruction waits long in the scheduler.
// The group's colours leave the kernel once, as 8-bit RGBA where nothing else is to be added.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shade_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernel_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// Pixels shaded light by light together: enough SIMD blocks that one light's square roots and
/// divisions overlap each other, few enough that the group's arrays (17 KiB) stay in the L1 cache.
/// Measured on S1 against 128 pixels: 1 % faster, S1-matte 4.5 % (AVX-512); 64 and 512 were slower.
constexpr std::size_t kGroupPixels = 256;
static_assert(kGroupPixels % 16 == 0, "a group is whole SIMD blocks of every target (spans are padded to 16)");

/// A group's per-pixel values that do not depend on the light, and its colour sums
/// (plain floats: SVE vectors cannot be members).
struct Group {
    HWY_ALIGN float r[kGroupPixels], g[kGroupPixels], b[kGroupPixels];
    HWY_ALIGN float ex[kGroupPixels], ey[kGroupPixels], ez[kGroupPixels];  // e, unit, toward the eye
    HWY_ALIGN float ne[kGroupPixels];  // n·e
};

/// What the phases of one positional light hand on, per pixel of the group.
struct LightStage {
    HWY_ALIGN float nL[kGroupPixels];          // n·L, 0 where the pixel is not lit
    HWY_ALIGN float d2[kGroupPixels];          // |L|²
    HWY_ALIGN float dist[kGroupPixels];        // d
    HWY_ALIGN float Lx[kGroupPixels], Ly[kGroupPixels], Lz[kGroupPixels];  // L (handed on: a store is cheaper than a subtraction)
    HWY_ALIGN float minusAxisL[kGroupPixels];  // spot: −axis·L = cos α · d
    HWY_ALIGN float attOverDist[kGroupPixels]; // att / d
    HWY_ALIGN float base[kGroupPixels];        // (n·h)² (Blinn-Phong) or r·e (Phong), clamped
    HWY_ALIGN float cosAlpha[kGroupPixels];    // spot: cos α, clamped
    bool active[kGroupPixels];                 // per block: some pixel is lit (else the block is skipped)
};

/// colours += (I ∘ r_d) w_d + (I ∘ r_s) w_s for the block at j.
template <bool kSpecular>
HWY_INLINE void AddLight(Group& grp, std::size_t j, const Light& light, VF wd, VF ws) {
    const DF d;
    VF r = hn::MulAdd(hn::Set(d, light.diffuseColor[0]), wd, hn::Load(d, grp.r + j));
    VF g = hn::MulAdd(hn::Set(d, light.diffuseColor[1]), wd, hn::Load(d, grp.g + j));
    VF b = hn::MulAdd(hn::Set(d, light.diffuseColor[2]), wd, hn::Load(d, grp.b + j));
    if constexpr (kSpecular) {
        r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
        g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
        b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
    }
    hn::Store(r, d, grp.r + j);
    hn::Store(g, d, grp.g + j);
    hn::Store(b, d, grp.b + j);
}

/// The group's pixel pointers (the span's arrays from the group's first pixel).
struct Pixels {
    const float* HWY_RESTRICT x;
    const float* HWY_RESTRICT y;
    const float* HWY_RESTRICT z;
    const float* HWY_RESTRICT nx;
    const float* HWY_RESTRICT ny;
    const float* HWY_RESTRICT nz;
    std::size_t count;  // a multiple of the lanes
};

/// The display step (core's applyDisplay) and round(255 v) (core's toLevel8), packed as RGBA
/// (R in the lowest byte, A = 255).
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> PackRgba8(VF cr, VF cg, VF cb, int displayMode) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    // Negatives and NaN to 0 (!(c > 0)).
    cr = hn::IfThenElseZero(hn::Gt(cr, zero), cr);
    cg = hn::IfThenElseZero(hn::Gt(cg, zero), cg);
    cb = hn::IfThenElseZero(hn::Gt(cb, zero), cb);
    if (displayMode == 1) {
        // Preserve hue: divide by the largest channel when it exceeds 1; an infinite channel
        // becomes 1 and the others 0.
        const VF largest = hn::Max(cr, hn::Max(cg, cb));
        const MF over = hn::Gt(largest, one);
        const VF inf = hn::Set(d, HUGE_VALF);
        const MF infinite = hn::Eq(largest, inf);
        const VF scale = hn::IfThenElse(over, hn::Div(one, largest), one);
        cr = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cr, inf), one), hn::Mul(cr, scale));
        cg = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cg, inf), one), hn::Mul(cg, scale));
        cb = hn::IfThenElse(infinite, hn::IfThenElseZero(hn::Eq(cb, inf), one), hn::Mul(cb, scale));
    }
    const VF scale255 = hn::Set(d, 255.0f), half = hn::Set(d, 0.5f);
    const auto lr = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cr, one), scale255, half)));
    const auto lg = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cg, one), scale255, half)));
    const auto lb = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(hn::Min(cb, one), scale255, half)));
    return hn::Or(hn::Or(lr, hn::ShiftLeft<8>(lg)), hn::Or(hn::ShiftLeft<16>(lb), hn::Set(du, 0xFF000000u)));
}


/// e at the pixels j … j + N − 1: the fixed direction of an infinite viewer, else
/// e = (eye − x) / |eye − x|; a pixel at the eye itself takes the camera's backward axis, as core does.
template <bool kApproximate>
HWY_INLINE void EyeAt(const Span& span, const Pixels& px, std::size_t j, VF& ex, VF& ey, VF& ez) {
    const DF d;
    if (span.eyeAtInfinity != 0) {
        ex = hn::Set(d, span.eye[0]);
        ey = hn::Set(d, span.eye[1]);
        ez = hn::Set(d, span.eye[2]);
        return;
    }
    const VF Ex = hn::Sub(hn::Set(d, span.eye[0]), hn::Load(d, px.x + j));
    const VF Ey = hn::Sub(hn::Set(d, span.eye[1]), hn::Load(d, px.y + j));
    const VF Ez = hn::Sub(hn::Set(d, span.eye[2]), hn::Load(d, px.z + j));
    const VF len = SquareRoot<kApproximate>(Dot3(Ex, Ey, Ez, Ex, Ey, Ez));
    const MF valid = hn::Gt(len, hn::Zero(d));
    const VF inv = Reciprocal<kApproximate>(len);
    ex = hn::IfThenElse(valid, hn::Mul(Ex, inv), hn::Set(d, span.fallbackEye[0]));
    ey = hn::IfThenElse(valid, hn::Mul(Ey, inv), hn::Set(d, span.fallbackEye[1]));
    ez = hn::IfThenElse(valid, hn::Mul(Ez, inv), hn::Set(d, span.fallbackEye[2]));
}

/// e and n·e for the group (they do not depend on the light).
template <bool kApproximate>
HWY_INLINE void EyeVectors(const Span& span, const Pixels& px, Group& grp) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t j = 0; j < px.count; j += N) {
        VF ex, ey, ez;
        EyeAt<kApproximate>(span, px, j, ex, ey, ez);
        hn::Store(ex, d, grp.ex + j);
        hn::Store(ey, d, grp.ey + j);
        hn::Store(ez, d, grp.ez + j);
        hn::Store(Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), ex, ey, ez), d, grp.ne + j);
    }
}

/// The output of one block: packed 8-bit RGBA after the display step, or linear RGB.
HWY_INLINE void StoreBlock(const Span& span, std::size_t i, VF r, VF g, VF b) {
    const DF d;
    if (span.packed != nullptr) {
        // A block never straddles two rows: a row is at least kMaxLanes pixels, a power of two.
        const std::size_t at = span.packedStride == 0 ? i
                                                       : (i >> span.packedRowShift) * span.packedStride +
                                                             (i & ((std::size_t(1) << span.packedRowShift) - 1));
        hn::StoreU(PackRgba8(r, g, b, span.displayMode), hn::RebindToUnsigned<DF>(), span.packed + at);
    } else {
        hn::StoreU(r, d, span.outR + i);
        hn::StoreU(g, d, span.outG + i);
        hn::StoreU(b, d, span.outB + i);
    }
}

/// The ambient term and the directional lights with a constant h (the lecture's remark: light and
/// eye at infinity): no square root, no division, so the colours stay in registers across those
/// lights and n is loaded once. (Writing the block out in this same loop, when no other light
/// follows, measured 10 % slower on AVX-512 than the separate output pass.)
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void AmbientAndConstantH(const Span& span, const Pixels& px, Group& grp) {
    WithPower<kApproximate>(span.specularPowerOfCos, [&](const auto& power) {
        const DF d;
        const std::size_t N = hn::Lanes(d);
        const VF zero = hn::Zero(d);
        for (std::size_t j = 0; j < px.count; j += N) {
            const VF nx = hn::Load(d, px.nx + j), ny = hn::Load(d, px.ny + j), nz = hn::Load(d, px.nz + j);
            VF r = hn::Set(d, span.ambient[0]), g = hn::Set(d, span.ambient[1]), b = hn::Set(d, span.ambient[2]);  // r_d ∘ I_a
            for (int k = 0; k < span.directionalConstH; ++k) {
                const Light& light = span.lights[k];
                const VF nl = Dot3(nx, ny, nz, light.position);
                const MF lit = hn::Gt(nl, zero);  // seed: no light from behind the surface
                if (hn::AllFalse(d, lit)) continue;  // behind the whole block
                const VF wd = hn::IfThenElseZero(lit, nl);
                r = hn::MulAdd(hn::Set(d, light.diffuseColor[0]), wd, r);
                g = hn::MulAdd(hn::Set(d, light.diffuseColor[1]), wd, g);
                b = hn::MulAdd(hn::Set(d, light.diffuseColor[2]), wd, b);
                if constexpr (kSpecular != SpecularModel::None) {
                    VF base;
                    if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                        base = ClampCosine(Dot3(nx, ny, nz, light.h));  // h once per frame
                    } else {
                        // r·e = 2 (n·l)(n·e) − l·e (e is unit at infinity)
                        base = ClampCosine(hn::MulAdd(hn::Add(nl, nl), hn::Load(d, grp.ne + j), hn::Set(d, -light.lDotE)));
                    }
                    const VF ws = hn::IfThenElseZero(lit, power(base));
                    r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
                    g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
                    b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
                }
            }
            hn::Store(r, d, grp.r + j);
            hn::Store(g, d, grp.g + j);
            hn::Store(b, d, grp.b + j);
        }
    });
}

/// e, n·e and the ambient term for the group, and the directional lights with a constant h
/// (the lecture's remark: light and eye at infinity): no square root, no division, so the colours
/// stay in registers across those lights and n is loaded once.
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void StartGroup(const Span& span, const Pixels& px, Group& grp) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    const Power& power = span.specularPowerOfCos;
    for (std::size_t j = 0; j < px.count; j += N) {
        const VF nx = hn::Load(d, px.nx + j), ny = hn::Load(d, px.ny + j), nz = hn::Load(d, px.nz + j);
        VF ne = zero;
        if constexpr (kSpecular != SpecularModel::None) {
            VF ex, ey, ez;
            EyeAt<kApproximate>(span, px, j, ex, ey, ez);
            ne = Dot3(nx, ny, nz, ex, ey, ez);
            hn::Store(ex, d, grp.ex + j);
            hn::Store(ey, d, grp.ey + j);
            hn::Store(ez, d, grp.ez + j);
            hn::Store(ne, d, grp.ne + j);
        }
        VF r = hn::Set(d, span.ambient[0]), g = hn::Set(d, span.ambient[1]), b = hn::Set(d, span.ambient[2]);  // r_d ∘ I_a
        for (int k = 0; k < span.directionalConstH; ++k) {
            const Light& light = span.lights[k];
            const VF nl = Dot3(nx, ny, nz, light.position);
            const MF lit = hn::Gt(nl, zero);  // seed: no light from behind the surface
            if (hn::AllFalse(d, lit)) continue;  // behind the whole block
            const VF wd = hn::IfThenElseZero(lit, nl);
            r = hn::MulAdd(hn::Set(d, light.diffuseColor[0]), wd, r);
            g = hn::MulAdd(hn::Set(d, light.diffuseColor[1]), wd, g);
            b = hn::MulAdd(hn::Set(d, light.diffuseColor[2]), wd, b);
            if constexpr (kSpecular != SpecularModel::None) {
                VF base;
                if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                    base = ClampCosine(Dot3(nx, ny, nz, light.h));  // h once per frame
                } else {
                    // r·e = 2 (n·l)(n·e) − l·e (e is unit at infinity)
                    base = ClampCosine(hn::MulAdd(hn::Add(nl, nl), ne, hn::Set(d, -light.lDotE)));
                }
                const VF ws = hn::IfThenElseZero(lit, RaisePower<kApproximate>(base, power));
                r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
                g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
                b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
            }
        }
        hn::Store(r, d, grp.r + j);
        hn::Store(g, d, grp.g + j);
        hn::Store(b, d, grp.b + j);
    }
}

/// A directional light with a local viewer: for Blinn-Phong one division per pixel.
template <SpecularModel kSpecular, bool kApproximate>
HWY_INLINE void DirectionalLight(const Light& light, const Power& power, const Pixels& px, Group& grp) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    const VF lx = hn::Set(d, light.position[0]), ly = hn::Set(d, light.position[1]), lz = hn::Set(d, light.position[2]);
    for (std::size_t j = 0; j < px.count; j += N) {
        const VF nl = Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), lx, ly, lz);
        const MF lit = hn::Gt(nl, zero);  // seed: no light from behind the surface
        if (hn::AllFalse(d, lit)) continue;
        VF ws = zero;
        if constexpr (kSpecular != SpecularModel::None) {
            const VF ex = hn::Load(d, grp.ex + j), ey = hn::Load(d, grp.ey + j), ez = hn::Load(d, grp.ez + j);
            const VF ne = hn::Load(d, grp.ne + j);
            VF base;
            if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                // (n·h)² = (n·l + n·e)² / |l + e|². |l + e|² is 2 + 2 l·e for unit vectors, but summed
                // as a squared length it keeps its digits where l ≈ −e (2 + 2 l·e would cancel). The
                // floor keeps l = −e (0/0) finite; the clamp to 1 then gives that limit's value
                // (n·h → 1 as n·l → 0), as core's halfVector does. n·h ≤ 0 (t ≤ 0) makes the base 0,
                // not the factor: with exponent 0 the factor is 1 (0^0 = 1).
                const VF sx = hn::Add(lx, ex), sy = hn::Add(ly, ey), sz = hn::Add(lz, ez);
                const VF hh = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), hn::Set(d, 1e-30f));
                const VF t = hn::Max(hn::Add(nl, ne), zero);
                base = hn::Min(hn::Mul(hn::Mul(t, t), Reciprocal<kApproximate>(hh)), one);
            } else {
                base = ClampCosine(hn::Sub(hn::Mul(hn::Add(nl, nl), ne), Dot3(ex, ey, ez, lx, ly, lz)));  // r·e = 2 (n·l)(n·e) − l·e
            }
            ws = hn::IfThenElseZero(lit, RaisePower<kApproximate>(base, power));
        }
        AddLight<kSpecular != SpecularModel::None>(grp, j, light, hn::IfThenElseZero(lit, nl), ws);
    }
}

/// Phase 1 of a point or spot light: L = p − x, |L|², n·L, the lit mask (n·L > 0, inside the cone),
/// d = √|L|². A block in which no pixel is lit skips the other phases (the model gives it 0): the
/// tile culling's test, per SIMD block, where the tile as a whole could not be skipped. Returns
/// whether any block is lit.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE bool LightGeometry(const Light& light, const Pixels& px, LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    const VF Px = hn::Set(d, light.position[0]), Py = hn::Set(d, light.position[1]), Pz = hn::Set(d, light.position[2]);
    const bool cone = kSpot && light.cosCutoff > -1.5f;
    bool any = false;
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        const VF Lx = hn::Sub(Px, hn::Load(d, px.x + j));
        const VF Ly = hn::Sub(Py, hn::Load(d, px.y + j));
        const VF Lz = hn::Sub(Pz, hn::Load(d, px.z + j));
        const VF d2 = Dot3(Lx, Ly, Lz, Lx, Ly, Lz);
        const VF nL = Dot3(hn::Load(d, px.nx + j), hn::Load(d, px.ny + j), hn::Load(d, px.nz + j), Lx, Ly, Lz);
        MF lit = hn::Gt(nL, zero);  // seed: no light from behind the surface
        if constexpr (kSpot) {
            const VF minusAxisL = hn::Neg(Dot3(Lx, Ly, Lz, light.axis));  // cos α · d
            // cos α ≥ cos Θ ⇔ −axis·L ≥ cos Θ · d ⇔ m |m| ≥ cos Θ |cos Θ| d² (x|x| is increasing),
            // which needs no square root, so the mask is known before d is.
            if (cone) {
                const VF coneSquared = hn::Set(d, light.cosCutoff * std::abs(light.cosCutoff));
                lit = hn::And(lit, hn::Ge(hn::Mul(minusAxisL, hn::Abs(minusAxisL)), hn::Mul(coneSquared, d2)));
            }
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
/// The first half gives the denominators: A = d · den (den = kc + kl d + kq d², att = 1/den) and,
/// for Blinn-Phong, B = |L + d e|² = d² |l + e|²; X is what is divided by: A·B, or A.
struct Denominators {
    VF dist, den, A, B, X;
};

template <SpecularModel kSpecular>
HWY_INLINE Denominators LightDenominators(const Light& light, const Group& grp, const LightStage& st, std::size_t j) {
    const DF d;
    Denominators q;
    q.dist = hn::Load(d, st.dist + j);
    q.den = hn::Set(d, 1.0f);
    if (light.attenuated != 0) {
        // 1 / (kc + kl d + kq d²); with kc = 0 the denominator is floored at 1e-30, as core caps
        // the factor at 1e30 (kc > 0 bounds it from below already).
        q.den = hn::MulAdd(hn::Set(d, light.kq), hn::Load(d, st.d2 + j), hn::MulAdd(hn::Set(d, light.kl), q.dist, hn::Set(d, light.kc)));
        if (light.floorDenominator != 0) q.den = hn::Max(q.den, hn::Set(d, 1e-30f));
        q.A = hn::Mul(q.dist, q.den);
    } else {
        q.A = q.dist;
    }
    if constexpr (kSpecular == SpecularModel::BlinnPhong) {
        // d² |l + e|² = |L + d e|² (= 2 d (d + L·e), which cancels where l ≈ −e; the sum keeps
        // its digits), floored: l = −e has no half vector (core's halfVector then takes n·h → 1,
        // which the clamp to 1 gives).
        const VF sx = hn::MulAdd(q.dist, hn::Load(d, grp.ex + j), hn::Load(d, st.Lx + j));
        const VF sy = hn::MulAdd(q.dist, hn::Load(d, grp.ey + j), hn::Load(d, st.Ly + j));
        const VF sz = hn::MulAdd(q.dist, hn::Load(d, grp.ez + j), hn::Load(d, st.Lz + j));
        q.B = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), hn::Set(d, 1e-20f));
        q.X = hn::Mul(q.A, q.B);  // one division for both denominators
    } else {
        q.B = q.A;
        q.X = q.A;
    }
    return q;
}

/// The second half, given inv = 1/X: att / d, and what needs it: (n·h)² or r·e, cos α.
template <SpecularModel kSpecular, bool kSpot>
HWY_INLINE void FinishLightTerms(const Light& light, const Group& grp, LightStage& st, std::size_t j,
                                 const Denominators& q, VF inv) {
    const DF d;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    const VF nL = hn::Load(d, st.nL + j);  // = n·L where lit; where not, phase 3 masks the sums
    const bool attenuated = light.attenuated != 0;
    VF attOverDist;
    if constexpr (kSpecular == SpecularModel::BlinnPhong) {
        attOverDist = hn::Mul(inv, q.B);
        // d (n·l + n·e): n·h from n·l + n·e before normalising; t ≤ 0 makes the base 0.
        const VF t = hn::Max(hn::MulAdd(hn::Load(d, grp.ne + j), q.dist, nL), zero);
        hn::Store(hn::Min(hn::Mul(hn::Mul(t, t), hn::Mul(inv, q.A)), one), d, st.base + j);
    } else if constexpr (kSpecular == SpecularModel::Phong) {
        attOverDist = inv;
        const VF invDist = attenuated ? hn::Mul(attOverDist, q.den) : attOverDist;  // 1/d
        const VF Le = Dot3(hn::Load(d, st.Lx + j), hn::Load(d, st.Ly + j), hn::Load(d, st.Lz + j), hn::Load(d, grp.ex + j),
                           hn::Load(d, grp.ey + j), hn::Load(d, grp.ez + j));
        const VF re = hn::Mul(hn::Sub(hn::Mul(hn::Add(nL, nL), hn::Load(d, grp.ne + j)), Le), invDist);  // (2 n·L n·e − L·e) / d
        hn::Store(ClampCosine(re), d, st.base + j);
    } else {
        attOverDist = inv;
    }
    if constexpr (kSpot) {
        const VF invDist = attenuated ? hn::Mul(attOverDist, q.den) : attOverDist;  // 1/d
        hn::Store(ClampCosine(hn::Mul(hn::Load(d, st.minusAxisL + j), invDist)), d, st.cosAlpha + j);
    }
    hn::Store(attOverDist, d, st.attOverDist + j);
}

/// Phase 2 of one light: one division per pixel.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void LightTerms(const Light& light, const Pixels& px, const Group& grp, LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!st.active[blk]) continue;
        const Denominators q = LightDenominators<kSpecular>(light, grp, st, j);
        FinishLightTerms<kSpecular, kSpot>(light, grp, st, j, q, Reciprocal<kApproximate>(q.X));
    }
}

/// Phase 2 of two lights at once, with one division for both where both light the block:
/// 1/Xa = Xb / (Xa Xb) and 1/Xb = Xa / (Xa Xb) (two more roundings, ~1 ULP). Where the product
/// leaves float's normal range (a light very near or very far), the block takes two divisions.
template <SpecularModel kSpecular, bool kApproximate, bool kSpotA, bool kSpotB>
HWY_INLINE void PairedLightTerms(const Light& a, const Light& b, const Pixels& px, const Group& grp, LightStage& sa,
                                 LightStage& sb) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF lowest = hn::Set(d, 1e-36f), highest = hn::Set(d, 1e36f);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!sa.active[blk]) {
            if (!sb.active[blk]) continue;
            const Denominators qb = LightDenominators<kSpecular>(b, grp, sb, j);
            FinishLightTerms<kSpecular, kSpotB>(b, grp, sb, j, qb, Reciprocal<kApproximate>(qb.X));
            continue;
        }
        const Denominators qa = LightDenominators<kSpecular>(a, grp, sa, j);
        if (!sb.active[blk]) {
            FinishLightTerms<kSpecular, kSpotA>(a, grp, sa, j, qa, Reciprocal<kApproximate>(qa.X));
            continue;
        }
        const Denominators qb = LightDenominators<kSpecular>(b, grp, sb, j);
        const VF product = hn::Mul(qa.X, qb.X);
        VF invA, invB;
        if (HWY_LIKELY(hn::AllTrue(d, hn::And(hn::Gt(product, lowest), hn::Lt(product, highest))))) {
            const VF inv = Reciprocal<kApproximate>(product);
            invA = hn::Mul(inv, qb.X);
            invB = hn::Mul(inv, qa.X);
        } else {
            invA = Reciprocal<kApproximate>(qa.X);
            invB = Reciprocal<kApproximate>(qb.X);
        }
        FinishLightTerms<kSpecular, kSpotA>(a, grp, sa, j, qa, invA);
        FinishLightTerms<kSpecular, kSpotB>(b, grp, sb, j, qb, invB);
    }
}

/// Phase 3 of a point or spot light: the spot factor cos^n α, the specular power, the lit mask and
/// the sums.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void LightSums(const Light& light, const Power& specularPower, const Pixels& px, Group& grp, LightStage& st) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    if constexpr (kSpot) RaiseAll<kApproximate>(light.spotPower, st.cosAlpha, st.active, px.count);
    if constexpr (kSpecular != SpecularModel::None) RaiseAll<kApproximate>(specularPower, st.base, st.active, px.count);
    for (std::size_t j = 0, blk = 0; j < px.count; j += N, ++blk) {
        if (!st.active[blk]) continue;
        const VF nL = hn::Load(d, st.nL + j);
        const MF lit = hn::Gt(nL, zero);
        VF delivered = hn::Load(d, st.attOverDist + j);  // f / (I d)
        if constexpr (kSpot) delivered = hn::Mul(delivered, hn::Load(d, st.cosAlpha + j));
        VF ws = zero;
        if constexpr (kSpecular != SpecularModel::None)
            ws = hn::IfThenElseZero(lit, hn::Mul(hn::Load(d, st.base + j), hn::Mul(delivered, hn::Load(d, st.dist + j))));
        // Masked: where not lit, d may be 0 and the factors infinite.
        AddLight<kSpecular != SpecularModel::None>(grp, j, light, hn::IfThenElseZero(lit, hn::Mul(nL, delivered)), ws);
    }
}

/// A point or spot light over the group, in three phases: one square root and one division per pixel.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_INLINE void PositionalLight(const Light& light, const Power& specularPower, const Pixels& px, Group& grp,
                                LightStage& st) {
    if (!LightGeometry<kSpecular, kApproximate, kSpot>(light, px, st)) return;
    LightTerms<kSpecular, kApproximate, kSpot>(light, px, grp, st);
    LightSums<kSpecular, kApproximate, kSpot>(light, specularPower, px, grp, st);
}

/// Two point or spot lights over the group: phase 1 of both, their divisions shared, phase 3 of
/// both. The square roots cannot be shared; the division for two costs one and three products.
template <SpecularModel kSpecular, bool kApproximate, bool kSpotA, bool kSpotB>
HWY_INLINE void PositionalPair(const Light& a, const Light& b, const Power& specularPower, const Pixels& px, Group& grp,
                               LightStage& sa, LightStage& sb) {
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
HWY_INLINE void PositionalLights(const Light* point, int points, const Light* spot, int spots, const Power& power,
                                 const Pixels& px, Group& grp, LightStage& sa, LightStage& sb) {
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

// GCC 12 stops with an internal compiler error (in its induction-variable pass, ivopts) on this
// function for SVE's scalable vectors; the pass is switched off there, for the SVE targets only.
#if HWY_ARCH_ARM_A64 && HWY_COMPILER_GCC_ACTUAL && (HWY_TARGET & (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128))
#define LIGHTLAB_NO_IVOPTS __attribute__((optimize("no-ivopts")))
#else
#define LIGHTLAB_NO_IVOPTS
#endif

/// The whole span, group by group: e, the ambient term, every light, the output.
template <SpecularModel kSpecular, bool kApproximate>
LIGHTLAB_NO_IVOPTS HWY_NOINLINE void ShadeSpanFor(const Span& span) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    const Light* directional = span.lights + span.directionalConstH;
    const Light* point = directional + span.directional;
    const Light* spot = point + span.point;
    // Blinn-Phong with a per-pixel h raises (n·h)²; the others raise the cosine itself.
    const Power power = kSpecular == SpecularModel::BlinnPhong ? span.specularPowerOfSquare : span.specularPowerOfCos;
    Group grp;
    LightStage sa, sb;
    for (std::size_t g0 = 0; g0 < span.count; g0 += kGroupPixels) {
        const Pixels px{span.x + g0,  span.y + g0,  span.z + g0,
                        span.nx + g0, span.ny + g0, span.nz + g0, std::min<std::size_t>(kGroupPixels, span.count - g0)};
        if (span.directional + span.point + span.spot == 0) {
            // Only directional lights with a constant h: one pass, written out at once.
            if (kSpecular == SpecularModel::Phong) EyeVectors<kApproximate>(span, px, grp);
            AmbientAndConstantH<kSpecular, kApproximate>(span, px, grp);
            for (std::size_t j = 0; j < px.count; j += N)
                StoreBlock(span, g0 + j, hn::Load(d, grp.r + j), hn::Load(d, grp.g + j), hn::Load(d, grp.b + j));
            continue;
        }
        StartGroup<kSpecular, kApproximate>(span, px, grp);
        for (int k = 0; k < span.directional; ++k) DirectionalLight<kSpecular, kApproximate>(directional[k], power, px, grp);
        PositionalLights<kSpecular, kApproximate>(point, span.point, spot, span.spot, power, px, grp, sa, sb);
        for (std::size_t j = 0; j < px.count; j += N)
            StoreBlock(span, g0 + j, hn::Load(d, grp.r + j), hn::Load(d, grp.g + j), hn::Load(d, grp.b + j));
    }
}

#undef LIGHTLAB_NO_IVOPTS

void ShadeSpan(const Span& span) {
    const bool approximate = span.rsqrtNewton != 0;
    switch (span.specular) {
        case SpecularModel::None:
            return approximate ? ShadeSpanFor<SpecularModel::None, true>(span) : ShadeSpanFor<SpecularModel::None, false>(span);
        case SpecularModel::Phong:
            return approximate ? ShadeSpanFor<SpecularModel::Phong, true>(span) : ShadeSpanFor<SpecularModel::Phong, false>(span);
        case SpecularModel::BlinnPhong:
            return approximate ? ShadeSpanFor<SpecularModel::BlinnPhong, true>(span)
                               : ShadeSpanFor<SpecularModel::BlinnPhong, false>(span);
    }
}

/// Linear RGB → packed RGBA after the display step (spans whose colours got core's scalar lights).
void FinishRgba8(const float* r, const float* g, const float* b, std::uint32_t count, int displayMode,
                 std::uint32_t* packed) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t i = 0; i < count; i += N)
        hn::StoreU(PackRgba8(hn::Load(d, r + i), hn::Load(d, g + i), hn::Load(d, b + i), displayMode),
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
    void (*shade)(const Span&);
    void (*finish)(const float*, const float*, const float*, std::uint32_t, int, std::uint32_t*);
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
    throw InputError("options", "simd target",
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

void shadeSpan(const Target& t, const Span& span) { entry(t).shade(span); }

void finishRgba8(const Target& t, const float* r, const float* g, const float* b, std::uint32_t count,
                 int displayMode, std::uint32_t* packed) {
    entry(t).finish(r, g, b, count, displayMode, packed);
}

void evaluatePower(const Target& t, const Power& power, const float* x, std::uint32_t count, float* out) {
    entry(t).power(power, x, count, out);
}

}  // namespace lightlab::fast::kernel
#endif  // HWY_ONCE
