// Tristimulus values, chromaticity, sRGB and white balance (colorimetry.hpp, docs/spectral.md#colorimetry).
#include "lightlab/spectral/colorimetry.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lightlab/errors.hpp"

namespace lightlab {

Xyz Mat3::apply(const Xyz& c) const {
    return {m[0][0] * c.X + m[0][1] * c.Y + m[0][2] * c.Z, m[1][0] * c.X + m[1][1] * c.Y + m[1][2] * c.Z,
            m[2][0] * c.X + m[2][1] * c.Y + m[2][2] * c.Z};
}

Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    return r;
}

Mat3 inverse(const Mat3& a) {
    const auto& m = a.m;
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (det == 0 || !std::isfinite(det)) throw std::invalid_argument("inverse: singular matrix");
    Mat3 r;
    r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return r;
}

BandWidth bandWidthFromNm(double nm, const std::string& field) {
    if (nm == 1) return BandWidth::Nm1;
    if (nm == 5) return BandWidth::Nm5;
    if (nm == 10) return BandWidth::Nm10;
    if (nm == 20) return BandWidth::Nm20;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", nm);
    throw InputError("", field, std::string(buf) + " nm is not a band width LightLab offers; expected 1, 5, 10 or 20");
}

SampledObserver::SampledObserver(const ColourMatchingFunctions& cmf, BandWidth band) : band_(band) {
    // λ_i = 380 + i Δλ up to 780 nm; each weight already holds the factor Δλ (docs/spectral.md#xyz).
    const double step = stepNm(band);
    const int n = int(std::lround((kVisibleLastNm - kVisibleFirstNm) / step));
    for (int i = 0; i <= n; ++i) {
        const double l = kVisibleFirstNm + i * step;
        nm_.push_back(l);
        x_.push_back(cmf.x.at(l) * step);
        y_.push_back(cmf.y.at(l) * step);
        z_.push_back(cmf.z.at(l) * step);
    }
}

Xyz SampledObserver::sums(const Spectrum& s) const {
    Xyz r;
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        const double v = s.at(nm_[i]);
        r.X += v * x_[i];
        r.Y += v * y_[i];
        r.Z += v * z_[i];
    }
    return r;
}

Xyz SampledObserver::sums(const Spectrum& a, const Spectrum& b) const {
    Xyz r;
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        const double v = a.at(nm_[i]) * b.at(nm_[i]);
        r.X += v * x_[i];
        r.Y += v * y_[i];
        r.Z += v * z_[i];
    }
    return r;
}

Xyz SampledObserver::sumsOfValues(const std::vector<double>& values) const {
    if (values.size() != nm_.size())
        throw std::invalid_argument("SampledObserver::sumsOfValues: one value per wavelength expected");
    Xyz r;
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        r.X += values[i] * x_[i];
        r.Y += values[i] * y_[i];
        r.Z += values[i] * z_[i];
    }
    return r;
}

Xyz lightXyz(const Spectrum& light, const SampledObserver& observer) {
    const Xyz s = observer.sums(light);
    if (!(s.Y > 0) || !std::isfinite(s.Y))
        throw std::invalid_argument("lightXyz: the light has no luminous power (Y = 0)");
    if (!std::isfinite(s.X) || !std::isfinite(s.Z))
        throw std::invalid_argument("lightXyz: the light's values overflow the sums");
    const double k = 100.0 / s.Y;  // docs/spectral.md#normalisation
    return {k * s.X, 100.0, k * s.Z};
}

Xyz surfaceXyz(const Spectrum& reflectance, const Spectrum& light, const SampledObserver& observer) {
    const double white = observer.sums(light).Y;
    if (!(white > 0) || !std::isfinite(white))
        throw std::invalid_argument("surfaceXyz: the light has no luminous power (Y = 0)");
    const double k = 100.0 / white;  // the perfect white under the light: Y = 100 (docs/spectral.md#normalisation)
    const Xyz s = observer.sums(reflectance, light);
    if (!std::isfinite(s.X) || !std::isfinite(s.Y) || !std::isfinite(s.Z))
        throw std::invalid_argument("surfaceXyz: the values overflow the sums");
    return {k * s.X, k * s.Y, k * s.Z};
}

Chromaticity chromaticity(const Xyz& c) {
    const double sum = c.X + c.Y + c.Z;
    if (sum == 0) return {0, 0};
    return {c.X / sum, c.Y / sum};
}

Uv uv1960(const Xyz& c) {
    const double d = c.X + 15 * c.Y + 3 * c.Z;
    if (d == 0) return {0, 0};
    return {4 * c.X / d, 6 * c.Y / d};
}

Uv uv1960(const Chromaticity& c) {
    const double d = -2 * c.x + 12 * c.y + 3;
    return {4 * c.x / d, 6 * c.y / d};
}

Xyz xyzFromChromaticity(const Chromaticity& c, double Y) {
    if (c.y == 0) return {0, 0, 0};
    return {c.x * Y / c.y, Y, (1 - c.x - c.y) * Y / c.y};
}

Mat3 xyzToLinearSrgbMatrix() {
    // Columns: the XYZ of the primaries (x, y, 1 - x - y), each scaled so that R = G = B = 1 gives the
    // D65 white with Y = 1 (docs/spectral.md#srgb); the inverse takes XYZ to RGB.
    const Chromaticity r{0.64, 0.33}, g{0.30, 0.60}, b{0.15, 0.06}, w{0.3127, 0.3290};
    Mat3 p;
    const Chromaticity prim[3] = {r, g, b};
    for (int j = 0; j < 3; ++j) {
        p.m[0][j] = prim[j].x / prim[j].y;
        p.m[1][j] = 1.0;
        p.m[2][j] = (1 - prim[j].x - prim[j].y) / prim[j].y;
    }
    const Xyz white = xyzFromChromaticity(w, 1.0);
    const Xyz s = inverse(p).apply(white);
    const double scale[3] = {s.X, s.Y, s.Z};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.m[i][j] *= scale[j];
    return inverse(p);
}

LinearRgb linearSrgbFromXyz(const Xyz& c) {
    static const Mat3 m = xyzToLinearSrgbMatrix();
    const Xyz r = m.apply({c.X / 100.0, c.Y / 100.0, c.Z / 100.0});
    return {r.X, r.Y, r.Z};
}

Mat3 chromaticAdaptation(const Xyz& fromWhite, const Xyz& toWhite, WhiteBalance method) {
    Mat3 identity;
    for (int i = 0; i < 3; ++i) identity.m[i][i] = 1.0;
    if (method == WhiteBalance::None) return identity;
    // Cone-like responses of each method (docs/spectral.md#white-balance), scaled per channel by the
    // ratio of the two whites' responses, and back to XYZ.
    static const Mat3 hpe{{{0.40024, 0.70760, -0.08081}, {-0.22630, 1.16532, 0.04570}, {0.0, 0.0, 0.91822}}};
    static const Mat3 bradford{{{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
    const Mat3& cone = method == WhiteBalance::VonKries ? hpe : bradford;
    const Xyz s = cone.apply(fromWhite), d = cone.apply(toWhite);
    if (s.X == 0 || s.Y == 0 || s.Z == 0)
        throw std::invalid_argument("chromaticAdaptation: the source white has a zero cone response");
    Mat3 gain;
    gain.m[0][0] = d.X / s.X;
    gain.m[1][1] = d.Y / s.Y;
    gain.m[2][2] = d.Z / s.Z;
    return inverse(cone) * gain * cone;
}

}  // namespace lightlab
