#pragma once
/// \file color.hpp
/// Color: the one type of every radiometric quantity (intensity, reflectance, radiance, result).
/// Linear RGB today; a spectral Color (N samples of λ) can replace it without touching the formulas,
/// because the formulas only use the per-channel operations below (docs/equations.md#conventions:
/// every photometric quantity depends on the wavelength λ).
#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab {

template <class Real> struct ColorT {
    Real r = 0, g = 0, b = 0;

    constexpr ColorT() = default;
    constexpr ColorT(Real red, Real green, Real blue) : r(red), g(green), b(blue) {}
    static constexpr ColorT gray(Real v) { return {v, v, v}; }

    template <class Other>
    constexpr explicit ColorT(const ColorT<Other>& c) : r(Real(c.r)), g(Real(c.g)), b(Real(c.b)) {}

    constexpr Real& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr Real operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    static constexpr int kChannels = 3;

    constexpr ColorT& operator+=(const ColorT& o) {
        r += o.r;
        g += o.g;
        b += o.b;
        return *this;
    }
};

/// Sum of two colours (superposition, E1: I = Σ_j I_j).
template <class Real> constexpr ColorT<Real> operator+(ColorT<Real> a, const ColorT<Real>& c) { return a += c; }
template <class Real> constexpr ColorT<Real> operator-(const ColorT<Real>& a, const ColorT<Real>& c) {
    return {a.r - c.r, a.g - c.g, a.b - c.b};
}
/// Per-channel product (the ∘ of E16: r_d ∘ I_a, reflectance times light).
template <class Real> constexpr ColorT<Real> operator*(const ColorT<Real>& a, const ColorT<Real>& c) {
    return {a.r * c.r, a.g * c.g, a.b * c.b};
}
template <class Real> constexpr ColorT<Real> operator*(const ColorT<Real>& a, Real s) {
    return {a.r * s, a.g * s, a.b * s};
}
template <class Real> constexpr ColorT<Real> operator*(Real s, const ColorT<Real>& a) { return a * s; }
template <class Real> constexpr ColorT<Real> operator/(const ColorT<Real>& a, Real s) {
    return {a.r / s, a.g / s, a.b / s};
}
template <class Real> constexpr bool operator==(const ColorT<Real>& a, const ColorT<Real>& c) {
    return a.r == c.r && a.g == c.g && a.b == c.b;
}

template <class Real> constexpr Real maxChannel(const ColorT<Real>& c) { return std::max({c.r, c.g, c.b}); }
template <class Real> constexpr Real minChannel(const ColorT<Real>& c) { return std::min({c.r, c.g, c.b}); }
template <class Real> constexpr bool isBlack(const ColorT<Real>& c) { return c.r == 0 && c.g == 0 && c.b == 0; }
template <class Real> bool isFinite(const ColorT<Real>& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

/// Overflow saturates: a channel beyond the largest finite value of Real (+∞ after an overflow)
/// becomes that value, so that a later · 0 gives 0 instead of NaN and the display step shows white
/// (docs/numerics.md, "Overflow"). From scene files, only the float paths can get here (a light
/// 1e-15 from the surface with kc = 0: 1e30 · 1e30 > 3.4e38). NaN is left alone: core never makes one.
template <class Real> ColorT<Real> saturateOverflow(ColorT<Real> c) {
    constexpr Real top = std::numeric_limits<Real>::max();
    for (int i = 0; i < ColorT<Real>::kChannels; ++i) {
        if (c[i] > top) c[i] = top;
        if (c[i] < -top) c[i] = -top;
    }
    return c;
}

/// A colour in the precision Real, saturated (a double of 1e300 is +∞ as a float).
template <class Real, class Other> ColorT<Real> saturatingConvert(const ColorT<Other>& c) {
    return saturateOverflow(ColorT<Real>(c));
}

using Color = ColorT<double>;  ///< the reference precision
using ColorF = ColorT<float>;  ///< the float paths

}  // namespace lightlab
