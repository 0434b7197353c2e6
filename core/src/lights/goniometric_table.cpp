#include "lightlab/lights/goniometric_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab {

std::string_view toString(TableInterpolation i) {
    switch (i) {
        case TableInterpolation::Nearest: return "nearest";
        case TableInterpolation::Bilinear: return "bilinear";
        case TableInterpolation::CatmullRom: return "catmull-rom";
    }
    return "bilinear";
}

std::string_view toString(PhotometricSystem s) {
    switch (s) {
        case PhotometricSystem::TypeC: return "C";
        case PhotometricSystem::TypeB: return "B";
        case PhotometricSystem::TypeA: return "A";
    }
    return "C";
}

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kAngleTolerance = 1e-9;

/// Where t falls between the entries of the ascending axis: index i and fraction f with
/// t = axis[i] + f (axis[i+1] − axis[i]). The axis has at least two entries and t is inside it.
void locate(const std::vector<double>& axis, double t, std::size_t& i, double& f) {
    auto it = std::upper_bound(axis.begin(), axis.end(), t);
    std::size_t hi = std::size_t(it - axis.begin());
    hi = std::clamp<std::size_t>(hi, 1, axis.size() - 1);
    i = hi - 1;
    const double span = axis[hi] - axis[i];
    f = span > 0 ? std::clamp((t - axis[i]) / span, 0.0, 1.0) : 0.0;
}

/// One of the (up to four) entries a cubic reads along one axis, with its weight. `reflected`: the
/// entry lies across the pole θ = 0° or 180°, i.e. in the opposite half-plane φ + 180°.
struct Tap {
    std::size_t index = 0;
    double weight = 0;
    bool reflected = false;
    double knot = 0;  ///< the entry's angle as the cubic sees it (±360° when wrapped)
};

/// At most four taps per axis, plus one more for each linearly extrapolated end (no heap per sample).
struct TapList {
    Tap taps[8];
    int count = 0;
    void push_back(const Tap& t) { taps[count++] = t; }
    const Tap* begin() const { return taps; }
    const Tap* end() const { return taps + count; }
};

/// A neighbour entry of the interval along one axis, as the spline sees it.
struct Neighbour {
    std::size_t index;
    double knot;
    bool reflected;
    bool ghost;  ///< beyond a non-periodic end: p = 2 p_end − p_inner (linear extrapolation)
};

/// The taps of a cubic Hermite spline with Catmull-Rom tangents on NON-uniform knots:
/// on [t0, t1] with fraction s, the tangents are m0 = (p1 − p−1)/(t1 − t−1), m1 = (p2 − p0)/(t2 − t0),
/// and I(s) = h00 p0 + h10 h m0 + h01 p1 + h11 h m1 (h = t1 − t0). On a uniform grid these are the
/// classic Catmull-Rom weights ½(−s³ + 2s² − s), ½(3s³ − 5s² + 2), ½(−3s³ + 4s² + s), ½(s³ − s²).
void hermiteWeights(double tm, double t0, double t1, double t2, double s, double w[4]) {
    const double h = t1 - t0, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double left = h / (t1 - tm), right = h / (t2 - t0);
    w[0] = -h10 * left;
    w[1] = h00 - h11 * right;
    w[2] = h01 + h10 * left;
    w[3] = h11 * right;
}

}  // namespace

bool GoniometricTable::phiIsPeriodic() const {
    return phiDeg.size() == 1 ||
           (phiDeg.size() >= 2 && std::abs(phiDeg.back() - phiDeg.front() - 360.0) < kAngleTolerance);
}

double GoniometricTable::maxValue() const {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

void GoniometricTable::tableCoordinates(double theta, double phi, double& first, double& second) const {
    if (system == PhotometricSystem::TypeC) {
        first = theta;
        second = phi;
        return;
    }
    // The direction in the light's frame (p, q, a) = (phi_zero, axis × phi_zero, axis).
    const double t = theta / kDegrees, f = phi / kDegrees;
    const double dp = std::sin(t) * std::cos(f), dq = std::sin(t) * std::sin(f), da = std::cos(t);
    if (system == PhotometricSystem::TypeB) {  // pole p: V = latitude toward p, H about p from a toward q
        first = std::atan2(dp, std::hypot(dq, da)) * kDegrees;
        second = std::atan2(dq, da) * kDegrees;
    } else {  // type A = type B turned 90° about a: pole q, H from a toward −p
        first = std::atan2(dq, std::hypot(dp, da)) * kDegrees;
        second = std::atan2(-dp, da) * kDegrees;
    }
}

bool GoniometricTable::contains(double theta, double phi) const {
    double first = 0, second = 0;
    tableCoordinates(theta, phi, first, second);
    return containsTableCoordinates(first, second);
}

double GoniometricTable::sample(double theta, double phi) const {
    double first = 0, second = 0;
    tableCoordinates(theta, phi, first, second);
    return sampleTableCoordinates(first, second);
}

bool GoniometricTable::containsTableCoordinates(double theta, double phi) const {
    if (thetaDeg.empty() || phiDeg.empty()) return false;
    if (theta < thetaDeg.front() - kAngleTolerance || theta > thetaDeg.back() + kAngleTolerance) return false;
    if (phiIsPeriodic()) return true;
    return phi >= phiDeg.front() - kAngleTolerance && phi <= phiDeg.back() + kAngleTolerance;
}

double GoniometricTable::sampleTableCoordinates(double theta, double phi) const {
    if (!containsTableCoordinates(theta, phi)) return 0.0;
    const std::size_t nTheta = thetaDeg.size(), nPhi = phiDeg.size();
    const bool periodic = phiIsPeriodic() && nPhi > 1;
    auto wrapPhi = [&](double a) {  // into [first, first + 360)
        return phiDeg.front() + std::fmod(std::fmod(a - phiDeg.front(), 360.0) + 360.0, 360.0);
    };
    if (periodic) phi = wrapPhi(phi);
    // Index and fraction along each axis (a single entry: index 0, fraction 0).
    std::size_t it = 0, ip = 0;
    double ft = 0, fp = 0;
    if (nTheta > 1) locate(thetaDeg, std::clamp(theta, thetaDeg.front(), thetaDeg.back()), it, ft);
    if (nPhi > 1) locate(phiDeg, std::clamp(phi, phiDeg.front(), phiDeg.back()), ip, fp);
    const std::size_t itNext = std::min(it + 1, nTheta - 1), ipNext = std::min(ip + 1, nPhi - 1);

    switch (interpolation) {
        case TableInterpolation::Nearest: return at(fp < 0.5 ? ip : ipNext, ft < 0.5 ? it : itNext);
        case TableInterpolation::Bilinear: {
            const double lowPhi = (1 - ft) * at(ip, it) + ft * at(ip, itNext);
            const double highPhi = (1 - ft) * at(ipNext, it) + ft * at(ipNext, itNext);
            return (1 - fp) * lowPhi + fp * highPhi;
        }
        case TableInterpolation::CatmullRom: break;
    }

    // Catmull-Rom: a tensor product of 1D cubics (four taps per axis).
    // Along φ, linear interpolation at a fixed θ entry: the value "across the pole" needs it.
    auto linearAlongPhi = [&](double a, std::size_t iTheta) {
        if (nPhi == 1) return at(0, iTheta);
        if (periodic) a = wrapPhi(a);
        if (a < phiDeg.front() - kAngleTolerance || a > phiDeg.back() + kAngleTolerance) return 0.0;
        std::size_t i = 0;
        double f = 0;
        locate(phiDeg, std::clamp(a, phiDeg.front(), phiDeg.back()), i, f);
        return (1 - f) * at(i, iTheta) + f * at(std::min(i + 1, nPhi - 1), iTheta);
    };

    // θ taps. At θ = 0° (or 180°) the meridian continues on the other side of the pole, at φ + 180°:
    // reading the entry there keeps the cubic smooth through the pole (a smooth distribution has no
    // kink at its axis). Elsewhere beyond an end the spline extrapolates linearly (one-sided tangent).
    TapList thetaTaps;
    if (nTheta == 1) {
        thetaTaps.push_back({0, 1.0, false, thetaDeg[0]});
    } else {
        const bool typeC = system == PhotometricSystem::TypeC;
        auto neighbour = [&](long k) -> Neighbour {
            if (k >= 0 && k < long(nTheta)) return {std::size_t(k), thetaDeg[std::size_t(k)], false, false};
            if (k < 0) {
                if (typeC && std::abs(thetaDeg.front()) < kAngleTolerance) return {1, -thetaDeg[1], true, false};
                return {0, 2 * thetaDeg[0] - thetaDeg[1], false, true};
            }
            if (typeC && std::abs(thetaDeg.back() - 180.0) < kAngleTolerance)
                return {nTheta - 2, 360.0 - thetaDeg[nTheta - 2], true, false};
            return {nTheta - 1, 2 * thetaDeg[nTheta - 1] - thetaDeg[nTheta - 2], false, true};
        };
        const Neighbour n[4] = {neighbour(long(it) - 1), neighbour(long(it)), neighbour(long(it) + 1),
                                neighbour(long(it) + 2)};
        double w[4];
        hermiteWeights(n[0].knot, n[1].knot, n[2].knot, n[3].knot, ft, w);
        for (int k = 0; k < 4; ++k) {
            if (!n[k].ghost) {
                thetaTaps.push_back({n[k].index, w[k], n[k].reflected, n[k].knot});
            } else {  // p_ghost = 2 p_end − p_inner
                const std::size_t inner = k == 0 ? 1 : nTheta - 2;
                thetaTaps.push_back({n[k].index, 2 * w[k], false, 0});
                thetaTaps.push_back({inner, -w[k], false, 0});
            }
        }
    }

    // φ taps: wrapped (with ±360° knots) when periodic, linearly extrapolated beyond non-periodic ends.
    TapList phiTaps;
    if (nPhi == 1) {
        phiTaps.push_back({0, 1.0, false, phiDeg[0]});
    } else {
        const long period = long(nPhi) - 1;  // periodic: the last entry repeats the first (φ and φ + 360°)
        auto neighbour = [&](long k) -> Neighbour {
            if (k >= 0 && k < long(nPhi)) return {std::size_t(k), phiDeg[std::size_t(k)], false, false};
            if (periodic) {
                if (k < 0) return {std::size_t(k + period), phiDeg[std::size_t(k + period)] - 360.0, false, false};
                return {std::size_t(k - period), phiDeg[std::size_t(k - period)] + 360.0, false, false};
            }
            if (k < 0) return {0, 2 * phiDeg[0] - phiDeg[1], false, true};
            return {nPhi - 1, 2 * phiDeg[nPhi - 1] - phiDeg[nPhi - 2], false, true};
        };
        const Neighbour n[4] = {neighbour(long(ip) - 1), neighbour(long(ip)), neighbour(long(ip) + 1),
                                neighbour(long(ip) + 2)};
        double w[4];
        hermiteWeights(n[0].knot, n[1].knot, n[2].knot, n[3].knot, fp, w);
        for (int k = 0; k < 4; ++k) {
            if (!n[k].ghost) {
                phiTaps.push_back({n[k].index, w[k], false, n[k].knot});
            } else {
                const std::size_t inner = k == 0 ? 1 : nPhi - 2;
                phiTaps.push_back({n[k].index, 2 * w[k], false, phiDeg[n[k].index]});
                phiTaps.push_back({inner, -w[k], false, phiDeg[inner]});
            }
        }
    }

    double sum = 0;
    for (const Tap& p : phiTaps) {
        double alongTheta = 0;
        for (const Tap& t : thetaTaps) {
            const double v = t.reflected ? linearAlongPhi(p.knot + 180.0, t.index) : at(p.index, t.index);
            alongTheta += t.weight * v;
        }
        sum += p.weight * alongTheta;
    }
    return std::max(0.0, sum);  // the cubic can overshoot below zero; intensities cannot
}

}  // namespace lightlab
