// Correlated colour temperature by a search along the Planckian locus (docs/spectral.md#cct).
#include "lightlab/spectral/correlated_colour_temperature.hpp"

#include <cmath>

#include "lightlab/spectral/blackbody.hpp"

namespace lightlab {

Uv planckianUv(double kelvin, const SampledObserver& observer) {
    std::vector<double> values;
    values.reserve(observer.wavelengthsNm().size());
    for (double nm : observer.wavelengthsNm()) values.push_back(planckRelative(nm, kelvin));
    return uv1960(observer.sumsOfValues(values));
}

CctResult correlatedColourTemperature(const Uv& uv, const SampledObserver& observer) {
    // The squared uv distance to the locus point of 1e6 / mired kelvin. The search runs over the
    // reciprocal temperature, in which the locus is nearly evenly spaced: a scan at 1 mired from 10 to
    // 1000 mired (100000 K to 1000 K), then a golden-section search in the best cell's neighbours.
    auto distance2 = [&](double mired) {
        const Uv p = planckianUv(1e6 / mired, observer);
        return (uv.u - p.u) * (uv.u - p.u) + (uv.v - p.v) * (uv.v - p.v);
    };
    const double lo = 10.0, hi = 1000.0;
    double best = lo, bestD = distance2(lo);
    for (double m = lo + 1; m <= hi; m += 1) {
        const double d = distance2(m);
        if (d < bestD) bestD = d, best = m;
    }
    double a = std::max(lo, best - 1), b = std::min(hi, best + 1);
    const double g = (std::sqrt(5.0) - 1) / 2;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = distance2(c), fd = distance2(d);
    while (b - a > 1e-9) {  // 1e-9 mired: far below 0.001 K anywhere in the range
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - g * (b - a), fc = distance2(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + g * (b - a), fd = distance2(d);
        }
    }
    const double mired = (a + b) / 2;
    CctResult r;
    r.kelvin = 1e6 / mired;
    const Uv p = planckianUv(r.kelvin, observer);
    const double dist = std::sqrt((uv.u - p.u) * (uv.u - p.u) + (uv.v - p.v) * (uv.v - p.v));
    r.duv = uv.v >= p.v ? dist : -dist;
    r.inRange = mired > lo + 1e-6 && mired < hi - 1e-6;
    return r;
}

}  // namespace lightlab
