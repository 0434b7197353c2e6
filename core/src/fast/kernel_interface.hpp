#pragma once
// The plain data the SIMD kernels read (shade_kernel.cpp, compiled once per instruction set), and
// the entry points that dispatch to the instruction set chosen at run time. Everything is float and
// relative to the span's origin: the kernels see no Scene, no variant, no double.
#include <cstdint>
#include <string>

namespace lightlab::fast::kernel {

enum class SpecularModel : std::int32_t { None = 0, Phong = 1, BlinnPhong = 2 };

/// How to raise a cosine (or a squared cosine) to a power inside the kernel.
enum class PowerKind : std::int32_t {
    One = 0,             ///< the factor is 1 (exponent 0; 0^0 = 1)
    Integer = 1,         ///< base^n by repeated squaring
    IntegerOfSqrt = 2,   ///< (√base)^n by repeated squaring (Blinn-Phong with an odd q, base = (n·h)²)
    General = 3,         ///< exp(p · log base), Highway's accurate exp/log
    Polynomial = 4,      ///< exp2(p · log2 base) with short polynomials (approximation)
    Schlick = 5,         ///< x / (n − n x + x) with x = base, or x = √base when sqrtBase (approximation)
};

struct Power {
    PowerKind kind = PowerKind::One;
    std::uint32_t n = 0;   ///< Integer, IntegerOfSqrt
    float p = 0;           ///< General, Polynomial: the exponent applied to the base as given
    float schlickN = 0;    ///< Schlick: n
    std::int32_t sqrtBase = 0;  ///< Schlick: the base is a squared cosine
};

/// One light as one span sees it.
struct Light {
    float position[3] = {0, 0, 0};     ///< Point, Spot: position − span origin. Directional*: unit l
    float h[3] = {0, 0, 1};            ///< DirectionalConstH: unit h
    float lDotE = 0;                   ///< DirectionalConstH: l · e
    float diffuseColor[3] = {0, 0, 0}; ///< I ∘ r_d (0 when the image shows no diffuse term)
    float specularColor[3] = {0, 0, 0};///< I ∘ r_s
    float kc = 1, kl = 0, kq = 0;      ///< attenuation 1 / (kc + kl d + kq d²)
    std::int32_t attenuated = 0;
    std::int32_t floorDenominator = 0; ///< kc < 1e-30: the denominator can approach 0, floor it (core caps at 1e30)
    float axis[3] = {0, 0, -1};        ///< Spot: unit, the way it shines
    float cosCutoff = -2;              ///< Spot: cos Θ; −2 = no cone (every direction inside)
    Power spotPower;                   ///< Spot: cos^n α
};

/// One span: pixels of one object in one tile, with the lights that can reach it, in the order
/// DirectionalConstH, Directional, Point, Spot.
struct Span {
    std::uint32_t count = 0;  ///< entries to shade, a multiple of kMaxLanes
    const float *x = nullptr, *y = nullptr, *z = nullptr;
    const float *nx = nullptr, *ny = nullptr, *nz = nullptr;
    float eye[3] = {0, 0, 1};         ///< eye position − origin, or the unit e when eyeAtInfinity
    float fallbackEye[3] = {0, 0, 1}; ///< e where a pixel coincides with the eye (camera's backward axis)
    std::int32_t eyeAtInfinity = 0;
    float ambient[3] = {0, 0, 0};     ///< r_d ∘ I_a (0 when the image shows no ambient term)
    SpecularModel specular = SpecularModel::None;
    Power specularPowerOfCos;         ///< applied to n·h (constant h) or r·e
    Power specularPowerOfSquare;      ///< applied to (n·h)² (Blinn-Phong with a per-pixel h)
    std::int32_t rsqrtNewton = 0;     ///< Approximations::rsqrtNewton
    const Light* lights = nullptr;
    std::int32_t directionalConstH = 0, directional = 0, point = 0, spot = 0;
    /// Output, count entries: packed 8-bit RGBA after the display step when `packed` is set
    /// (nothing else is to be added to the span), else linear RGB in outR, outG, outB.
    float *outR = nullptr, *outG = nullptr, *outB = nullptr;
    std::uint32_t* packed = nullptr;
    /// With packedStride > 0 the span is whole rows of 2^packedRowShift pixels, one image row apart,
    /// and `packed` is its first pixel in the image: entry i goes to
    /// packed + (i >> packedRowShift) · packedStride + (i mod 2^packedRowShift). Else entry i to packed + i.
    std::uint32_t packedStride = 0, packedRowShift = 0;
    std::int32_t displayMode = 0;     ///< for `packed`: 0 = clamp, 1 = preserve hue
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

void shadeSpan(const Target&, const Span&);
/// The display step and 8-bit conversion: linear RGB → packed RGBA (R in the lowest byte, A = 255).
/// displayMode: 0 = clamp, 1 = preserve hue. count is a multiple of kMaxLanes.
void finishRgba8(const Target&, const float* r, const float* g, const float* b, std::uint32_t count,
                 int displayMode, std::uint32_t* packed);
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
