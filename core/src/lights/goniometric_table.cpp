#include "lightlab/lights/goniometric_table.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

std::string_view toString(TableInterpolation i) {
    switch (i) {
        case TableInterpolation::Nearest: return "nearest";
        case TableInterpolation::Bilinear: return "bilinear";
        case TableInterpolation::CatmullRom: return "catmull-rom";
    }
    return "bilinear";
}

namespace {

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

/// Catmull-Rom weights for the four entries i−1, i, i+1, i+2 at fraction f (uniform form).
void catmullRomWeights(double f, double w[4]) {
    const double f2 = f * f, f3 = f2 * f;
    w[0] = 0.5 * (-f3 + 2 * f2 - f);
    w[1] = 0.5 * (3 * f3 - 5 * f2 + 2);
    w[2] = 0.5 * (-3 * f3 + 4 * f2 + f);
    w[3] = 0.5 * (f3 - f2);
}

}  // namespace

bool GoniometricTable::phiIsPeriodic() const {
    return phiDeg.size() == 1 || (phiDeg.size() >= 2 && std::abs(phiDeg.back() - phiDeg.front() - 360.0) < 1e-9);
}

double GoniometricTable::maxValue() const {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

bool GoniometricTable::contains(double theta, double phi) const {
    if (thetaDeg.empty() || phiDeg.empty()) return false;
    if (theta < thetaDeg.front() - 1e-9 || theta > thetaDeg.back() + 1e-9) return false;
    if (phiIsPeriodic()) return true;
    return phi >= phiDeg.front() - 1e-9 && phi <= phiDeg.back() + 1e-9;
}

double GoniometricTable::sample(double theta, double phi) const {
    if (!contains(theta, phi)) return 0.0;
    const std::size_t nTheta = thetaDeg.size(), nPhi = phiDeg.size();
    if (phiIsPeriodic() && nPhi > 1) {  // bring φ into [first, first + 360)
        phi = phiDeg.front() + std::fmod(std::fmod(phi - phiDeg.front(), 360.0) + 360.0, 360.0);
    }
    // Index and fraction along each axis (a single entry: index 0, fraction 0).
    std::size_t it = 0, ip = 0;
    double ft = 0, fp = 0;
    if (nTheta > 1) locate(thetaDeg, std::clamp(theta, thetaDeg.front(), thetaDeg.back()), it, ft);
    if (nPhi > 1) locate(phiDeg, std::clamp(phi, phiDeg.front(), phiDeg.back()), ip, fp);
    const std::size_t itNext = std::min(it + 1, nTheta - 1), ipNext = std::min(ip + 1, nPhi - 1);

    switch (interpolation) {
        case TableInterpolation::Nearest:
            return at(fp < 0.5 ? ip : ipNext, ft < 0.5 ? it : itNext);
        case TableInterpolation::Bilinear: {
            const double lowPhi = (1 - ft) * at(ip, it) + ft * at(ip, itNext);
            const double highPhi = (1 - ft) * at(ipNext, it) + ft * at(ipNext, itNext);
            return (1 - fp) * lowPhi + fp * highPhi;
        }
        case TableInterpolation::CatmullRom: {
            // Neighbours beyond the ends repeat the end entry (θ), or wrap when φ is periodic.
            auto thetaIndex = [&](long k) { return std::size_t(std::clamp<long>(k, 0, long(nTheta) - 1)); };
            auto phiIndex = [&](long k) {
                if (nPhi == 1) return std::size_t(0);
                if (phiIsPeriodic()) {  // the last entry repeats the first (φ and φ + 360°)
                    const long period = long(nPhi) - 1;
                    return std::size_t(((k % period) + period) % period);
                }
                return std::size_t(std::clamp<long>(k, 0, long(nPhi) - 1));
            };
            double wt[4], wp[4];
            catmullRomWeights(ft, wt);
            catmullRomWeights(fp, wp);
            double sum = 0;
            for (int a = 0; a < 4; ++a) {
                double row = 0;
                for (int b = 0; b < 4; ++b) row += wt[b] * at(phiIndex(long(ip) + a - 1), thetaIndex(long(it) + b - 1));
                sum += wp[a] * row;
            }
            return std::max(0.0, sum);  // the cubic can overshoot below zero; intensities cannot
        }
    }
    return 0.0;
}

}  // namespace lightlab
