// The fast path's SIMD kernels, compiled once per instruction set (Google Highway's foreach_target:
// SSE4, AVX2, AVX-512 on x86-64; NEON, SVE, SVE2 on ARM64; plain C++ everywhere) and chosen at run
// time. One call shades one span: the pixels of one object in one tile, kMaxLanes at a time.
//
// The model (DESIGN section 1), per pixel and light j:
//   I = r_d ∘ I_a + Σ_j f_j ∘ ( r_d max(0, n·l_j) + r_s S_j ),   f_j = I_j · att_j · spot_j
// rewritten exactly so that every light costs one square root and one division:
//   L = p_j − x, d = |L|, den = kc + kl d + kq d²           (att = 1/den)
//   n·l = n·L / d,  att · n·l = n·L / (d · den)             (one reciprocal ...)
//   Blinn-Phong, with h·h = 2 + 2 l·e for unit l, e and n·h taken from n·l + n·e before normalising:
//     (n·h)² = (n·L + (n·e) d)² / (2 d (d + L·e))          (... of the product of both denominators)
//   Phong: r·e = 2 (n·l)(n·e) − l·e                        (no r vector)
//   spot: cos α = −axis·L / d, inside when −axis·L ≥ cos Θ · d (no division for the test)
// Powers with integer exponents go by repeated squaring; (n·h)^q = ((n·h)²)^(q/2).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shade_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernel_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::fast::kernel {
namespace HWY_NAMESPACE {

/// The span's arrays as local restrict pointers: the stores to the colours cannot change the
/// pointers or the count (without this the compiler reloads them after every store).
struct Arrays {
    std::size_t count;
    const float* HWY_RESTRICT x;
    const float* HWY_RESTRICT y;
    const float* HWY_RESTRICT z;
    const float* HWY_RESTRICT nx;
    const float* HWY_RESTRICT ny;
    const float* HWY_RESTRICT nz;
    float* HWY_RESTRICT r;
    float* HWY_RESTRICT g;
    float* HWY_RESTRICT b;
    float* HWY_RESTRICT ex;
    float* HWY_RESTRICT ey;
    float* HWY_RESTRICT ez;
    float* HWY_RESTRICT ne;
    explicit Arrays(const Span& s)
        : count(s.count), x(s.x), y(s.y), z(s.z), nx(s.nx), ny(s.ny), nz(s.nz), r(s.outR), g(s.outG), b(s.outB),
          ex(s.ex), ey(s.ey), ez(s.ez), ne(s.ne) {}
};

/// A light's colours, copied out of the Light so that the compiler sees they cannot change while
/// the pass stores colours (it then broadcasts them once). Plain floats: SVE vectors cannot be members.
struct LightColors {
    float dr, dg, db, sr, sg, sb;
    explicit LightColors(const Light& light)
        : dr(light.diffuseColor[0]), dg(light.diffuseColor[1]), db(light.diffuseColor[2]),
          sr(light.specularColor[0]), sg(light.specularColor[1]), sb(light.specularColor[2]) {}
};

/// Adds one light's share to the span's colours: out += (I ∘ r_d) w_d + (I ∘ r_s) w_s.
template <bool kSpecular>
HWY_INLINE void Accumulate(const Arrays& a, std::size_t i, const LightColors& c, VF wd, VF ws) {
    const DF d;
    VF r = hn::MulAdd(hn::Set(d, c.dr), wd, hn::Load(d, a.r + i));
    VF g = hn::MulAdd(hn::Set(d, c.dg), wd, hn::Load(d, a.g + i));
    VF b = hn::MulAdd(hn::Set(d, c.db), wd, hn::Load(d, a.b + i));
    if constexpr (kSpecular) {
        r = hn::MulAdd(hn::Set(d, c.sr), ws, r);
        g = hn::MulAdd(hn::Set(d, c.sg), ws, g);
        b = hn::MulAdd(hn::Set(d, c.sb), ws, b);
    }
    hn::Store(r, d, a.r + i);
    hn::Store(g, d, a.g + i);
    hn::Store(b, d, a.b + i);
}

// Software pipelining (the lecture's hint: "split the light loop into phases so that independent
// work overlaps"). A positional light's pass runs in three stages per block of pixels:
//   1. geometry and the square root,   2. the division,   3. powers, masks and sums,
// and step s issues stage 1 of block s, stage 2 of block s − kLag and stage 3 of block s − 2 kLag.
// The stages hand their values over through a small ring of buffers. Each stage's inputs are long
// ready when it is issued, so the processor's scheduler is not filled with work waiting on a square
// root or division (each ~20 cycles), and the divider and the multiply-add units stay busy together.
// Without this the same code runs at about half the speed (docs/performance.md).
constexpr std::size_t kLag = 4;           // blocks between stages
constexpr std::size_t kRing = 16;         // blocks kept (a power of two > 2 kLag)
constexpr std::size_t kStageLanes = 16;   // = kMaxLanes, the most floats per block

HWY_INLINE std::size_t Slot(std::size_t block) { return (block & (kRing - 1)) * kStageLanes; }

/// e and n·e per pixel (they do not depend on the light), and the colours start at r_d ∘ I_a.
template <bool kApproximate>
HWY_NOINLINE void PreparePixels(const Span& span, bool needEye) {
    const DF d;
    const Arrays a(span);
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    const VF ar = hn::Set(d, span.ambient[0]), ag = hn::Set(d, span.ambient[1]), ab = hn::Set(d, span.ambient[2]);
    const VF eyeX = hn::Set(d, span.eye[0]), eyeY = hn::Set(d, span.eye[1]), eyeZ = hn::Set(d, span.eye[2]);
    const VF fbX = hn::Set(d, span.fallbackEye[0]), fbY = hn::Set(d, span.fallbackEye[1]), fbZ = hn::Set(d, span.fallbackEye[2]);
    const bool atInfinity = span.eyeAtInfinity != 0;
    for (std::size_t i = 0; i < a.count; i += N) {
        hn::Store(ar, d, a.r + i);
        hn::Store(ag, d, a.g + i);
        hn::Store(ab, d, a.b + i);
    }
    if (!needEye) return;
    if (atInfinity) {
        for (std::size_t i = 0; i < a.count; i += N) {
            hn::Store(eyeX, d, a.ex + i);
            hn::Store(eyeY, d, a.ey + i);
            hn::Store(eyeZ, d, a.ez + i);
            hn::Store(Dot3(hn::Load(d, a.nx + i), hn::Load(d, a.ny + i), hn::Load(d, a.nz + i), eyeX, eyeY, eyeZ), d, a.ne + i);
        }
        return;
    }
    // e = (eye − x) / |eye − x|, pipelined like the light passes: the square root of block s is
    // issued with the division of block s − kLag. A pixel at the eye itself takes the camera's
    // backward axis.
    HWY_ALIGN float length[kRing * kStageLanes];
    const std::size_t blocks = a.count / N;
    for (std::size_t step = 0; step < blocks + kLag; ++step) {
        if (step < blocks) {
            const std::size_t i = step * N;
            const VF Ex = hn::Sub(eyeX, hn::Load(d, a.x + i));
            const VF Ey = hn::Sub(eyeY, hn::Load(d, a.y + i));
            const VF Ez = hn::Sub(eyeZ, hn::Load(d, a.z + i));
            hn::Store(SquareRoot<kApproximate>(Dot3(Ex, Ey, Ez, Ex, Ey, Ez)), d, length + Slot(step));
        }
        if (step >= kLag) {
            const std::size_t block = step - kLag, i = block * N;
            const VF len = hn::Load(d, length + Slot(block));
            const MF valid = hn::Gt(len, zero);
            const VF inv = Reciprocal<kApproximate>(len);
            const VF ex = hn::IfThenElse(valid, hn::Mul(hn::Sub(eyeX, hn::Load(d, a.x + i)), inv), fbX);
            const VF ey = hn::IfThenElse(valid, hn::Mul(hn::Sub(eyeY, hn::Load(d, a.y + i)), inv), fbY);
            const VF ez = hn::IfThenElse(valid, hn::Mul(hn::Sub(eyeZ, hn::Load(d, a.z + i)), inv), fbZ);
            hn::Store(ex, d, a.ex + i);
            hn::Store(ey, d, a.ey + i);
            hn::Store(ez, d, a.ez + i);
            hn::Store(Dot3(hn::Load(d, a.nx + i), hn::Load(d, a.ny + i), hn::Load(d, a.nz + i), ex, ey, ez), d, a.ne + i);
        }
    }
}

// One pass over the span per light: the iterations are independent, so the processor overlaps the
// square root and division of one step with the multiply-adds of the next, and every branch inside
// (the exponent's squaring loop) takes the same way in every step.

/// Every directional light with a constant h, in one pass: no square root, no division and no long
/// chain, so the colours stay in registers across the lights and n is loaded once per pixel.
template <SpecularModel kSpecular, bool kApproximate>
HWY_NOINLINE void DirectionalConstantHPass(const Span& span, const Light* lights, int count) {
    const DF d;
    const Arrays a(span);
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d);
    const Power power = span.specularPowerOfCos;
    for (std::size_t i = 0; i < a.count; i += N) {
        const VF nx = hn::Load(d, a.nx + i), ny = hn::Load(d, a.ny + i), nz = hn::Load(d, a.nz + i);
        VF ne = zero;
        if constexpr (kSpecular == SpecularModel::Phong) ne = hn::Load(d, a.ne + i);
        VF r = hn::Load(d, a.r + i), g = hn::Load(d, a.g + i), b = hn::Load(d, a.b + i);
        for (int k = 0; k < count; ++k) {
            const Light& light = lights[k];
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
                    // r·e = 2 (n·l)(n·e) − l·e
                    base = ClampCosine(hn::MulAdd(hn::Add(nl, nl), ne, hn::Set(d, -light.lDotE)));
                }
                const VF ws = hn::IfThenElseZero(lit, RaisePower<kApproximate>(base, power));
                r = hn::MulAdd(hn::Set(d, light.specularColor[0]), ws, r);
                g = hn::MulAdd(hn::Set(d, light.specularColor[1]), ws, g);
                b = hn::MulAdd(hn::Set(d, light.specularColor[2]), ws, b);
            }
        }
        hn::Store(r, d, a.r + i);
        hn::Store(g, d, a.g + i);
        hn::Store(b, d, a.b + i);
    }
}

/// A directional light with e per pixel (a local viewer). For Blinn-Phong one division per pixel,
/// pipelined: the division of block s is issued with the power and sums of block s − kLag.
template <SpecularModel kSpecular, bool kApproximate>
HWY_NOINLINE void DirectionalPass(const Span& span, const Light& light) {
    const DF d;
    const Arrays a(span);
    const LightColors colors(light);
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d), tiny = hn::Set(d, 1e-30f);
    const VF lx = hn::Set(d, light.position[0]), ly = hn::Set(d, light.position[1]), lz = hn::Set(d, light.position[2]);
    const Power power = kSpecular == SpecularModel::BlinnPhong ? span.specularPowerOfSquare : span.specularPowerOfCos;
    HWY_ALIGN float nlStage[kRing * kStageLanes], baseStage[kRing * kStageLanes];
    bool active[kRing] = {};
    const std::size_t blocks = a.count / N, lag = kSpecular == SpecularModel::None ? 0 : kLag;
    for (std::size_t step = 0; step < blocks + lag; ++step) {
        if (step < blocks) {
            const std::size_t i = step * N, k = Slot(step);
            const VF nl = Dot3(hn::Load(d, a.nx + i), hn::Load(d, a.ny + i), hn::Load(d, a.nz + i), lx, ly, lz);
            active[step & (kRing - 1)] = !hn::AllFalse(d, hn::Gt(nl, zero));  // else the light is behind the whole block
            hn::Store(nl, d, nlStage + k);
            if (!active[step & (kRing - 1)]) {
                // nothing more for this block
            } else if constexpr (kSpecular == SpecularModel::BlinnPhong) {
                // (n·h)² = (n·l + n·e)² / |l + e|². |l + e|² is 2 + 2 l·e for unit vectors, but summed
                // as a squared length it keeps its digits where l ≈ −e (2 + 2 l·e would cancel). The
                // floor keeps l = −e (0/0) finite; the clamp to 1 then gives that limit's value
                // (n·h → 1 as n·l → 0), as core's halfVector does. n·h ≤ 0 (t ≤ 0) makes the base 0,
                // not the factor: with exponent 0 the factor is 1 (0^0 = 1).
                const VF sx = hn::Add(lx, hn::Load(d, a.ex + i));
                const VF sy = hn::Add(ly, hn::Load(d, a.ey + i));
                const VF sz = hn::Add(lz, hn::Load(d, a.ez + i));
                const VF t = hn::Add(nl, hn::Load(d, a.ne + i));
                const VF hh = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), tiny);
                const VF nh2 = ClampCosine(hn::Mul(hn::Mul(t, t), Reciprocal<kApproximate>(hh)));
                hn::Store(hn::IfThenElseZero(hn::Gt(t, zero), nh2), d, baseStage + k);
            } else if constexpr (kSpecular == SpecularModel::Phong) {
                const VF le = Dot3(hn::Load(d, a.ex + i), hn::Load(d, a.ey + i), hn::Load(d, a.ez + i), lx, ly, lz);
                const VF re = hn::Sub(hn::Mul(hn::Add(nl, nl), hn::Load(d, a.ne + i)), le);  // r·e = 2 (n·l)(n·e) − l·e
                hn::Store(ClampCosine(re), d, baseStage + k);
            }
        }
        if (step >= lag && active[(step - lag) & (kRing - 1)]) {
            const std::size_t block = step - lag, i = block * N, k = Slot(block);
            const VF nl = hn::Load(d, nlStage + k);
            const MF lit = hn::Gt(nl, zero);  // seed: no light from behind the surface
            VF ws = zero;
            if constexpr (kSpecular != SpecularModel::None)
                ws = hn::IfThenElseZero(lit, RaisePower<kApproximate>(hn::Load(d, baseStage + k), power));
            Accumulate<kSpecular != SpecularModel::None>(a, i, colors, hn::IfThenElseZero(lit, nl), ws);
        }
    }
}

/// Per block: what the stages of a positional light hand on.
struct PositionalStage {
    // stage 1 → 2
    HWY_ALIGN float Lx[kRing * kStageLanes], Ly[kRing * kStageLanes], Lz[kRing * kStageLanes];  // L = p − x
    HWY_ALIGN float d2[kRing * kStageLanes];          // |L|²
    HWY_ALIGN float Le[kRing * kStageLanes];          // L·e
    HWY_ALIGN float minusAxisL[kRing * kStageLanes];  // spot: −axis·L = cos α · d
    HWY_ALIGN float invDist[kRing * kStageLanes];     // rsqrt variant: 1/d from the estimate
    // stage 1 → 3 and 2 → 3
    HWY_ALIGN float nL[kRing * kStageLanes];          // n·L (the sign says lit)
    HWY_ALIGN float dist[kRing * kStageLanes];        // d
    HWY_ALIGN float attOverDist[kRing * kStageLanes]; // att / d
    HWY_ALIGN float base[kRing * kStageLanes];        // (n·h)² (Blinn-Phong) or r·e (Phong), clamped
    HWY_ALIGN float cosAlpha[kRing * kStageLanes];    // spot: cos α, clamped
    HWY_ALIGN float lit[kRing * kStageLanes];         // 1 where n·L > 0 (and inside the cone), else 0
    bool active[kRing];                               // some pixel of the block is lit: else skip it
};


/// Point and spot lights: one square root and one division per light and pixel.
template <SpecularModel kSpecular, bool kApproximate, bool kSpot>
HWY_NOINLINE void PositionalPass(const Span& span, const Light& light) {
    const DF d;
    const Arrays a(span);
    const LightColors colors(light);
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    const VF px = hn::Set(d, light.position[0]), py = hn::Set(d, light.position[1]), pz = hn::Set(d, light.position[2]);
    const VF ax = hn::Set(d, light.axis[0]), ay = hn::Set(d, light.axis[1]), az = hn::Set(d, light.axis[2]);
    const VF kc = hn::Set(d, light.kc), kl = hn::Set(d, light.kl), kq = hn::Set(d, light.kq);
    const VF coneSquared = hn::Set(d, light.cosCutoff * std::abs(light.cosCutoff));  // cos Θ |cos Θ|
    const VF denFloor = hn::Set(d, 1e-30f), hFloor = hn::Set(d, 1e-20f);
    const bool attenuated = light.attenuated != 0, floorDenominator = light.floorDenominator != 0;
    const bool cone = light.cosCutoff > -1.5f;
    const Power spotPower = light.spotPower;
    const Power specularPower = kSpecular == SpecularModel::BlinnPhong ? span.specularPowerOfSquare : span.specularPowerOfCos;
    PositionalStage st;

    const std::size_t blocks = a.count / N;
    for (std::size_t step = 0; step < blocks + 2 * kLag; ++step) {
    // The three stages are written out in the loop (as lambdas GCC does not always inline them).
    if (step < blocks) {
        // Stage 1: L = p − x, |L|², n·L, the lit mask (n·L > 0, inside the cone), L·e, d = √|L|².
        // A block in which no pixel is lit skips everything after the mask (the model gives it 0):
        // the tile culling's test, per SIMD block, where the tile as a whole could not be skipped.
        const std::size_t block = step, i = block * N, k = Slot(block);
        const VF Lx = hn::Sub(px, hn::Load(d, a.x + i));
        const VF Ly = hn::Sub(py, hn::Load(d, a.y + i));
        const VF Lz = hn::Sub(pz, hn::Load(d, a.z + i));
        const VF d2 = Dot3(Lx, Ly, Lz, Lx, Ly, Lz);
        const VF nL = Dot3(hn::Load(d, a.nx + i), hn::Load(d, a.ny + i), hn::Load(d, a.nz + i), Lx, Ly, Lz);
        MF lit = hn::Gt(nL, zero);  // seed: no light from behind the surface
        VF minusAxisL = zero;
        if constexpr (kSpot) {
            minusAxisL = hn::Neg(Dot3(Lx, Ly, Lz, ax, ay, az));  // cos α · d
            // cos α ≥ cos Θ ⇔ −axis·L ≥ cos Θ · d ⇔ m |m| ≥ cos Θ |cos Θ| d² (x|x| is increasing),
            // which needs no square root, so the mask is known before d is.
            if (cone) lit = hn::And(lit, hn::Ge(hn::Mul(minusAxisL, hn::Abs(minusAxisL)), hn::Mul(coneSquared, d2)));
        }
        const bool active = !hn::AllFalse(d, lit);
        st.active[block & (kRing - 1)] = active;
        if (active) {
            hn::Store(nL, d, st.nL + k);
            hn::Store(hn::IfThenElseZero(lit, one), d, st.lit + k);
            if constexpr (kSpecular == SpecularModel::Phong)
                hn::Store(Dot3(Lx, Ly, Lz, hn::Load(d, a.ex + i), hn::Load(d, a.ey + i), hn::Load(d, a.ez + i)), d, st.Le + k);
            if constexpr (kSpot) hn::Store(minusAxisL, d, st.minusAxisL + k);
            if constexpr (kSpecular == SpecularModel::BlinnPhong) {  // handed on: a store is cheaper than a subtraction
                hn::Store(Lx, d, st.Lx + k);
                hn::Store(Ly, d, st.Ly + k);
                hn::Store(Lz, d, st.Lz + k);
            }
            hn::Store(d2, d, st.d2 + k);
            if constexpr (kApproximate) {
                const VF invDist = ReciprocalSqrt<true>(d2);
                hn::Store(invDist, d, st.invDist + k);
                hn::Store(hn::Mul(d2, invDist), d, st.dist + k);
            } else {
                hn::Store(hn::Sqrt(d2), d, st.dist + k);
            }
        }
    }
    if (step >= kLag && step < blocks + kLag && st.active[(step - kLag) & (kRing - 1)]) {
        // Stage 2: attenuation, the one division, and what needs it: (n·h)², r·e, cos α.
        const std::size_t block = step - kLag, i = block * N, k = Slot(block);
        const VF dist = hn::Load(d, st.dist + k), d2 = hn::Load(d, st.d2 + k), nL = hn::Load(d, st.nL + k);
        VF den = one;
        if (attenuated) {
            // 1 / (kc + kl d + kq d²); with kc = 0 the denominator is floored at 1e-30, as core caps
            // the factor at 1e30 (kc > 0 bounds it from below already).
            den = hn::MulAdd(kq, d2, hn::MulAdd(kl, dist, kc));
            if (floorDenominator) den = hn::Max(den, denFloor);
        }
        const VF A = attenuated ? hn::Mul(dist, den) : dist;  // d · den
        VF attOverDist;
        if constexpr (kSpecular == SpecularModel::BlinnPhong) {
            // d² |l + e|² = |L + d e|² (= 2 d (d + L·e), which cancels where l ≈ −e; the sum keeps
            // its digits), floored: l = −e has no half vector (core's halfVector then takes n·h → 1,
            // which the clamp to 1 gives).
            const VF ne = hn::Load(d, a.ne + i);
            const VF sx = hn::MulAdd(dist, hn::Load(d, a.ex + i), hn::Load(d, st.Lx + k));
            const VF sy = hn::MulAdd(dist, hn::Load(d, a.ey + i), hn::Load(d, st.Ly + k));
            const VF sz = hn::MulAdd(dist, hn::Load(d, a.ez + i), hn::Load(d, st.Lz + k));
            const VF B = hn::Max(Dot3(sx, sy, sz, sx, sy, sz), hFloor);
            const VF r = Reciprocal<kApproximate>(hn::Mul(A, B));  // one division for both denominators
            attOverDist = hn::Mul(r, B);
            const VF t = hn::MulAdd(ne, dist, nL);  // d (n·l + n·e): n·h from n·l + n·e before normalising
            const VF nh2 = hn::Min(hn::Mul(hn::Mul(t, t), hn::Mul(r, A)), one);
            hn::Store(hn::IfThenElseZero(hn::Gt(t, zero), nh2), d, st.base + k);
        } else {
            attOverDist = Reciprocal<kApproximate>(A);
        }
        VF invDist = zero;
        if constexpr (kSpot || kSpecular == SpecularModel::Phong) {
            if constexpr (kApproximate) invDist = hn::Load(d, st.invDist + k);
            else invDist = attenuated ? hn::Mul(attOverDist, den) : attOverDist;
        }
        if constexpr (kSpecular == SpecularModel::Phong) {
            const VF ne = hn::Load(d, a.ne + i), Le = hn::Load(d, st.Le + k);
            const VF re = hn::Mul(hn::Sub(hn::Mul(hn::Add(nL, nL), ne), Le), invDist);  // (2 n·L n·e − L·e) / d
            hn::Store(ClampCosine(re), d, st.base + k);
        }
        if constexpr (kSpot)
            hn::Store(ClampCosine(hn::Mul(hn::Load(d, st.minusAxisL + k), invDist)), d, st.cosAlpha + k);
        hn::Store(attOverDist, d, st.attOverDist + k);
    }
    if (step >= 2 * kLag && st.active[(step - 2 * kLag) & (kRing - 1)]) {
        // Stage 3: spot factor, specular power, the lit mask and the sums.
        const std::size_t block = step - 2 * kLag, i = block * N, k = Slot(block);
        const VF nL = hn::Load(d, st.nL + k);
        const MF lit = hn::Gt(hn::Load(d, st.lit + k), zero);
        VF delivered = hn::Load(d, st.attOverDist + k);  // f / (I d)
        if constexpr (kSpot)
            delivered = hn::Mul(delivered, RaisePower<kApproximate>(hn::Load(d, st.cosAlpha + k), spotPower));
        VF ws = zero;
        if constexpr (kSpecular != SpecularModel::None) {
            const VF factor = RaisePower<kApproximate>(hn::Load(d, st.base + k), specularPower);
            ws = hn::IfThenElseZero(lit, hn::Mul(factor, hn::Mul(delivered, hn::Load(d, st.dist + k))));
        }
        Accumulate<kSpecular != SpecularModel::None>(a, i, colors, hn::IfThenElseZero(lit, hn::Mul(nL, delivered)), ws);
    }
    }
}

template <SpecularModel kSpecular, bool kApproximate>
void ShadeSpanFor(const Span& span) {
    PreparePixels<kApproximate>(span, kSpecular != SpecularModel::None);
    const Light* light = span.lights;
    if (span.directionalConstH > 0) DirectionalConstantHPass<kSpecular, kApproximate>(span, light, span.directionalConstH);
    light += span.directionalConstH;
    for (int k = 0; k < span.directional; ++k) DirectionalPass<kSpecular, kApproximate>(span, *light++);
    for (int k = 0; k < span.point; ++k) PositionalPass<kSpecular, kApproximate, false>(span, *light++);
    for (int k = 0; k < span.spot; ++k) PositionalPass<kSpecular, kApproximate, true>(span, *light++);
}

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

/// The display step (core's applyDisplay) and round(255 v) (core's toLevel8), packed as RGBA.
void FinishRgba8(const float* r, const float* g, const float* b, std::uint32_t count, int displayMode,
                 std::uint32_t* packed) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const std::size_t N = hn::Lanes(d);
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    const VF scale255 = hn::Set(d, 255.0f), half = hn::Set(d, 0.5f);
    for (std::size_t i = 0; i < count; i += N) {
        // Negatives and NaN to 0 (!(c > 0)).
        VF cr = hn::Load(d, r + i), cg = hn::Load(d, g + i), cb = hn::Load(d, b + i);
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
        cr = hn::Min(cr, one);
        cg = hn::Min(cg, one);
        cb = hn::Min(cb, one);
        const auto lr = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(cr, scale255, half)));
        const auto lg = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(cg, scale255, half)));
        const auto lb = hn::BitCast(du, hn::ConvertTo(di, hn::MulAdd(cb, scale255, half)));
        const auto rgba = hn::Or(hn::Or(lr, hn::ShiftLeft<8>(lg)), hn::Or(hn::ShiftLeft<16>(lb), hn::Set(du, 0xFF000000u)));
        hn::StoreU(rgba, du, packed + i);
    }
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
