// CIE 13.3 colour rendering index (docs/spectral.md#cri).
#include "lightlab/spectral/colour_rendering.hpp"

#include <cmath>
#include <stdexcept>

#include "lightlab/spectral/blackbody.hpp"

namespace lightlab {

namespace {

/// c and d of the von Kries transform in uv (docs/spectral.md#cri-adaptation).
struct Cd {
    double c, d;
};
Cd cdOf(const Uv& p) { return {(4 - p.u - 10 * p.v) / p.v, (1.708 * p.v + 0.404 - 1.481 * p.u) / p.v}; }

/// CIE 1964 U*, V*, W* against the white (u0, v0) (docs/spectral.md#cri-uvw).
struct Uvw {
    double U, V, W;
};
Uvw uvwOf(double Y, const Uv& p, const Uv& white) {
    const double W = 25 * std::cbrt(Y) - 17;
    return {13 * W * (p.u - white.u), 13 * W * (p.v - white.v), W};
}

}  // namespace

ColourRendering colourRendering(const Spectrum& light, const ColordData& data, BandWidth band) {
    const SampledObserver observer(data.cmf(), band);
    ColourRendering r;
    const Uv uvk = uv1960(lightXyz(light, observer));
    r.cct = correlatedColourTemperature(uvk, observer);
    if (!r.cct.inRange)
        throw std::invalid_argument("colourRendering: the light has no correlated colour temperature in 1000-100000 K");
    // The reference: a blackbody below 5000 K, CIE daylight from 5000 K (CIE 13.3).
    r.daylightReference = r.cct.kelvin >= 5000;
    if (r.daylightReference && r.cct.kelvin > 25000)
        throw std::invalid_argument(
            "colourRendering: CIE daylight, the reference above 5000 K, is defined up to 25000 K");
    const Spectrum reference =
        r.daylightReference ? daylightSpectrum(r.cct.kelvin, data.daylight()) : blackbodySpectrum(r.cct.kelvin);
    const Uv uvr = uv1960(lightXyz(reference, observer));
    r.dc = std::hypot(uvk.u - uvr.u, uvk.v - uvr.v);

    const Cd k = cdOf(uvk), ref = cdOf(uvr);
    const auto& samples = data.testColourSamples();
    for (std::size_t i = 0; i < samples.size() && i < r.special.size(); ++i) {
        const Xyz ti = surfaceXyz(samples[i].spectrum, light, observer);
        const Xyz ri = surfaceXyz(samples[i].spectrum, reference, observer);
        // The test sample's chromaticity, adapted to the reference white (von Kries in uv, CIE 13.3).
        const Cd s = cdOf(uv1960(ti));
        const double cc = ref.c / k.c * s.c, dd = ref.d / k.d * s.d;
        const double den = 16.518 + 1.481 * cc - dd;
        const Uv adapted{(10.872 + 0.404 * cc - 4 * dd) / den, 5.520 / den};
        const Uvw a = uvwOf(ti.Y, adapted, uvr), b = uvwOf(ri.Y, uv1960(ri), uvr);
        const double dE = std::sqrt((a.U - b.U) * (a.U - b.U) + (a.V - b.V) * (a.V - b.V) + (a.W - b.W) * (a.W - b.W));
        r.special[i] = 100 - 4.6 * dE;  // docs/spectral.md#cri-index
    }
    double sum = 0;
    for (int i = 0; i < 8; ++i) sum += r.special[std::size_t(i)];
    r.ra = sum / 8;
    return r;
}

}  // namespace lightlab
