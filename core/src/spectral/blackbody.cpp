// Planck's law and CIE daylight (blackbody.hpp).
#include "lightlab/spectral/blackbody.hpp"

#include <cmath>
#include <stdexcept>

namespace lightlab {

namespace {
/// λ^-5 / (exp(c2/(λT)) - 1) with λ in metres (docs/spectral.md#planck); expm1 keeps it exact when
/// c2/(λT) is small (high temperatures).
double planckShape(double nm, double kelvin) {
    const double metres = nm * 1e-9;
    return 1.0 / (std::pow(metres, 5) * std::expm1(kPlanckC2 / (metres * kelvin)));
}
}  // namespace

double planckRelative(double nm, double kelvin) { return planckShape(nm, kelvin) / planckShape(560.0, kelvin); }

Spectrum blackbodySpectrum(double kelvin) {
    if (!std::isfinite(kelvin) || kelvin < 100 || kelvin > 1e6)
        throw std::invalid_argument("blackbodySpectrum: the temperature must be in [100, 1e6] K");
    std::vector<double> nm, v;
    for (int l = 360; l <= 830; ++l) {
        nm.push_back(l);
        v.push_back(planckRelative(l, kelvin));
    }
    return Spectrum(std::move(nm), std::move(v));
}

Spectrum daylightSpectrum(double kelvin, const DaylightBasis& basis) {
    if (!std::isfinite(kelvin) || kelvin < 4000 || kelvin > 25000)
        throw std::invalid_argument("daylightSpectrum: the CIE daylight formula holds for 4000-25000 K");
    // The chromaticity of CIE daylight on its locus, then the weights of S1 and S2 (docs/spectral.md#daylight).
    const double t = kelvin, t2 = t * t, t3 = t2 * t;
    const double xd = t <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                                : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
    const double yd = -3.000 * xd * xd + 2.870 * xd - 0.275;
    const double m = 0.0241 + 0.2562 * xd - 0.7341 * yd;
    const double m1 = (-1.3515 - 1.7703 * xd + 5.9114 * yd) / m;
    const double m2 = (0.0300 - 31.4424 * xd + 30.0717 * yd) / m;
    std::vector<double> nm = basis.s0.wavelengthsNm(), v;
    for (double l : nm) v.push_back(basis.s0.at(l) + m1 * basis.s1.at(l) + m2 * basis.s2.at(l));
    return Spectrum(std::move(nm), std::move(v));
}

}  // namespace lightlab
