#pragma once
// The plain data the SIMD kernels read (shade_kernel.cpp and its kernel_*-inl.h headers, compiled
// once per instruction set), and the entry points that dispatch to the instruction set chosen at run
// time. Everything is float and relative to the span's origin: the kernels see no Scene, no variant,
// no double.
#include <cstdint>
#include <string>

#include "lightlab/fast/shading_choices.hpp"
#include "lightlab/lighting_model.hpp"

namespace lightlab::fast::kernel {

/// The specular term a span's material takes (None: r_s = 0, a Lambert scene, or a term image without it).
enum class SpecularModel : std::uint8_t { None, Phong, BlinnPhong };

/// A power x^p as the kernel raises it: the plan's method (PowerMethod) with its exponent in float.
struct Power {
    PowerMethod method = PowerMethod::One;
    std::uint32_t n = 0;  ///< Integer: the exponent
    float p = 0;          ///< General, Polynomial: the exponent applied to the base as given
    float schlickN = 0;   ///< Schlick: n
    /// Integer, Schlick: the base given is a squared cosine, raise its square root (Blinn-Phong's
    /// (n·h)² with an odd q, or Schlick's x = n·h). General and Polynomial halve p instead, and an
    /// even q is raised as ((n·h)²)^(q/2).
    bool sqrtOfBase = false;
};

/// One light as one span sees it.
struct SpanLight {
    float direction[3] = {0, 0, 1};      ///< DirectionalConstH, Directional: unit l (E4)
    float position[3] = {0, 0, 0};       ///< Point, Spot: p − span origin (E3)
    float h[3] = {0, 0, 1};              ///< DirectionalConstH: unit h (E14, E25)
    float lDotE = 0;                     ///< DirectionalConstH: l · e
    float diffuseColor[3] = {0, 0, 0};   ///< I ∘ r_d (0 when the image shows no diffuse term)
    float specularColor[3] = {0, 0, 0};  ///< I ∘ r_s
    float kc = 1, kl = 0, kq = 0;        ///< attenuation 1 / (kc + kl d + kq d²) (E6)
    bool attenuated = false;             ///< [kc, kl, kq] ≠ [1, 0, 0]
    bool floorDenominator = false;       ///< kc < 1e-30: the denominator can approach 0, floor it (core caps at 1e30)
    float axis[3] = {0, 0, -1};          ///< Spot: unit, the way it shines
    bool coneTest = false;  ///< Spot: test cos α ≥ cos Θ (false: a cutoff ≥ 180°, every direction inside)
    float cosCutoff = -1;   ///< Spot with coneTest: cos Θ (E7)
    Power spotPower;        ///< Spot: cos^n α (E7)
};

/// One call of the kernel: the pixels of one object in one tile (a fast::Span), the lights that can
/// reach them, listed by LightPath (DirectionalConstH, Directional, Point, Spot), and where the
/// colours go.
struct SpanJob {
    std::uint32_t count = 0;  ///< entries to shade, a multiple of kMaxLanes
    const float *x = nullptr, *y = nullptr, *z = nullptr;
    const float *nx = nullptr, *ny = nullptr, *nz = nullptr;
    float eye[3] = {0, 0, 1};          ///< eye position − origin, or the unit e when eyeAtInfinity (E5)
    float fallbackEye[3] = {0, 0, 1};  ///< e where a pixel coincides with the eye (camera's backward axis)
    bool eyeAtInfinity = false;
    float ambient[3] = {0, 0, 0};  ///< r_d ∘ I_a (0 when the image shows no ambient term) (E10)
    SpecularModel specular = SpecularModel::None;
    Power specularPowerOfCos;     ///< applied to n·h (constant h) or r·e
    Power specularPowerOfSquare;  ///< applied to (n·h)² (Blinn-Phong with a per-pixel h)
    bool rsqrtNewton = false;     ///< Approximations::rsqrtNewton
    const SpanLight* lights = nullptr;
    std::uint32_t lightCount[kKernelLightPaths] = {0, 0, 0, 0};  ///< per LightPath, in `lights` in that order
    /// Output, count entries: packed 8-bit RGBA after the display step when `packed` is set
    /// (nothing else is to be added to the span), else linear RGB in outR, outG, outB.
    float *outR = nullptr, *outG = nullptr, *outB = nullptr;
    std::uint32_t* packed = nullptr;
    /// With packedStride > 0 the span is whole rows of 2^packedRowShift pixels, one image row apart,
    /// and `packed` is its first pixel in the image: entry i goes to
    /// packed + (i >> packedRowShift) · packedStride + (i mod 2^packedRowShift). Else entry i to packed + i.
    std::uint32_t packedStride = 0, packedRowShift = 0;
    DisplayMode display = DisplayMode::Clamp;  ///< for `packed` (E18, E19)

    std::uint32_t countOf(LightPath path) const { return lightCount[int(path)]; }
    /// The first light of a path.
    const SpanLight* lightsOf(LightPath path) const {
        const SpanLight* first = lights;
        for (int p = 0; p < int(path); ++p) first += lightCount[p];
        return first;
    }
};

/// Which compiled instruction set runs the kernels.
struct Target {
    std::int64_t hwyTarget = 0;  ///< Highway's HWY_* bit
    int index = -1;              ///< into the kernel tables (internal)
};

/// The widest compiled target this CPU supports that is no wider than `cap` (0 = no cap).
Target chooseTarget(std::int64_t cap);
/// The same with the cap given by name ("" or "best": no cap; "avx2", "emu128", ...); throws
/// InputError listing the known names for a name that is not a target.
Target chooseTarget(const std::string& capName);
/// Lower-case name of a Highway target bit ("avx3", "avx2", "sse4", "neon", "emu128", ...).
std::string targetName(std::int64_t hwyTarget);
/// Every compiled target this CPU supports, widest first (Highway bits).
std::int64_t supportedTargetsMask();
int floatLanes(const Target&);

void shadeSpan(const Target&, const SpanJob&);
/// The display step and 8-bit conversion (E18–E20): linear RGB → packed RGBA (R in the lowest byte,
/// A = 255). count is a multiple of kMaxLanes.
void finishRgba8(const Target&, const float* r, const float* g, const float* b, std::uint32_t count,
                 DisplayMode display, std::uint32_t* packed);
/// x^p as the kernel computes it (for the tests of the power functions): out[i] = power(x[i]).
/// count is a multiple of kMaxLanes; x ≥ 0.
void evaluatePower(const Target&, const Power&, const float* x, std::uint32_t count, float* out);

/// Flush denormals to zero on this thread while alive (x86: MXCSR FTZ/DAZ). Values below 1.2e-38
/// cannot change an image, but on x86 each denormal costs a ~100-cycle microcode assist, and
/// cos^32 of a grazing angle is one. Restores the previous mode.
class DenormalsAreZero {
public:
    DenormalsAreZero();
    ~DenormalsAreZero();
    DenormalsAreZero(const DenormalsAreZero&) = delete;
    DenormalsAreZero& operator=(const DenormalsAreZero&) = delete;

private:
    std::uint32_t saved_ = 0;
};

}  // namespace lightlab::fast::kernel
