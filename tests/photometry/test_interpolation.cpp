// Interpolation between table entries (E8: the table is interpolated between its entries
// werden"): what each method reproduces exactly, and its order of accuracy on a smooth distribution.
#include <cmath>
#include <numbers>
#include <random>

#include "lightlab/lights/goniometric_table.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kRadians = std::numbers::pi / 180;

namespace {

GoniometricTable tabulate(const std::vector<double>& theta, const std::vector<double>& phi, double (*f)(double, double),
                          TableInterpolation interpolation) {
    GoniometricTable t;
    t.thetaDeg = theta;
    t.phiDeg = phi;
    t.interpolation = interpolation;
    for (double p : phi)
        for (double th : theta) t.values.push_back(f(th, p));
    return t;
}

std::vector<double> steps(double from, double to, double h) {
    std::vector<double> v;
    for (double a = from; a <= to + 1e-9; a += h) v.push_back(a);
    return v;
}

/// A smooth distribution on the sphere (not just in θ, φ: smooth through the poles), always > 0:
/// a lobe toward w, a cos² term and a tilt.
double smoothOnSphere(double thetaDeg, double phiDeg) {
    const double t = thetaDeg * kRadians, p = phiDeg * kRadians;
    const double x = std::sin(t) * std::cos(p), y = std::sin(t) * std::sin(p), z = std::cos(t);
    const double wx = 0.5, wy = 0.2, wz = 0.8, wn = std::sqrt(wx * wx + wy * wy + wz * wz);
    return std::exp(2 * ((x * wx + y * wy + z * wz) / wn - 1)) + 0.3 * z * z + 0.1 * x + 0.15;
}

/// RMS error over directions uniform on the sphere (fixed seed).
double rmsError(const GoniometricTable& t) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double sum = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const double theta = std::acos(2 * u(rng) - 1) / kRadians, phi = 360 * u(rng);
        const double e = t.sample(theta, phi) - smoothOnSphere(theta, phi);
        sum += e * e;
    }
    return std::sqrt(sum / n);
}

}  // namespace

TEST_CASE("every interpolation returns the table's entries at the entries", "[interpolation]") {
    const auto theta = std::vector<double>{0, 7, 20, 45, 90, 130, 180};
    const auto phi = std::vector<double>{0, 30, 100, 250, 360};
    for (auto i : {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        const GoniometricTable t = tabulate(theta, phi, smoothOnSphere, i);
        for (std::size_t p = 0; p + 1 < phi.size(); ++p)
            for (std::size_t k = 0; k < theta.size(); ++k) {
                if (theta[k] == 0 || theta[k] == 180) continue;  // a pole has one value for all φ only if f does
                CHECK(t.sample(theta[k], phi[p]) == Approx(t.at(p, k)).epsilon(1e-12));
            }
    }
}

TEST_CASE("bilinear and Catmull-Rom reproduce a linear function on a non-uniform grid", "[interpolation]") {
    // No pole in range (θ 10…80) and a non-periodic φ range: the ends extrapolate linearly.
    auto linear = [](double th, double ph) { return 2 + 0.03 * th + 0.01 * ph; };
    const auto theta = std::vector<double>{10, 13, 25, 26, 50, 80};
    const auto phi = std::vector<double>{0, 5, 40, 90};
    for (auto i : {TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        const GoniometricTable t = tabulate(theta, phi, +linear, i);
        for (double th = 10; th <= 80; th += 1.7)
            for (double ph = 0; ph <= 90; ph += 2.3) CHECK(t.sample(th, ph) == Approx(linear(th, ph)).epsilon(1e-12));
    }
}

TEST_CASE("Catmull-Rom reproduces a quadratic on a uniform grid (its tangents are exact for it)", "[interpolation]") {
    auto quadratic = [](double th, double ph) { return 1 + 0.001 * (th - 40) * (th - 40) + 0.0002 * ph * ph; };
    const GoniometricTable t =
        tabulate(steps(10, 80, 10), steps(0, 90, 15), +quadratic, TableInterpolation::CatmullRom);
    // Inside (away from the linearly extrapolated end intervals).
    for (double th = 20; th <= 70; th += 1.3)
        for (double ph = 15; ph <= 75; ph += 2.1) CHECK(t.sample(th, ph) == Approx(quadratic(th, ph)).epsilon(1e-12));
}

TEST_CASE("Catmull-Rom is clamped to >= 0 where the cubic overshoots below zero", "[interpolation]") {
    GoniometricTable t;
    t.thetaDeg = {0, 10, 20, 30, 40};
    t.phiDeg = {0};
    t.values = {0, 0, 1, 0, 0};
    t.interpolation = TableInterpolation::CatmullRom;
    // Between 30° and 40° the cubic dips below 0 (its tangent at 30° is −1/20 per degree).
    for (double th = 30.5; th < 40; th += 0.5) CHECK(t.sample(th, 0) == 0.0);
    CHECK(t.sample(25, 0) > 0.5);  // and overshoots nothing on the way down from the peak
}

TEST_CASE("a periodic phi range is continuous across 0 = 360 degrees for every interpolation", "[interpolation]") {
    for (auto i : {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        const GoniometricTable t = tabulate(steps(0, 180, 15), steps(0, 360, 30), smoothOnSphere, i);
        for (double th : {20.0, 75.0, 140.0}) {
            CHECK(t.sample(th, 359.9999) == Approx(t.sample(th, 0.0001)).epsilon(1e-5));
            CHECK(t.sample(th, -30) == Approx(t.sample(th, 330)).epsilon(1e-12));
            CHECK(t.sample(th, 400) == Approx(t.sample(th, 40)).epsilon(1e-12));
        }
    }
}

TEST_CASE("orders of accuracy on a smooth distribution: nearest 1, bilinear 2, Catmull-Rom 3",
          "[interpolation][convergence]") {
    // The error of each method when the table step halves from 5° to 2.5°: 2^order.
    struct Case {
        TableInterpolation interpolation;
        double lo, hi;  // the observed order must lie in [lo, hi]
    };
    for (const Case& c : {Case{TableInterpolation::Nearest, 0.85, 1.15}, Case{TableInterpolation::Bilinear, 1.85, 2.15},
                          Case{TableInterpolation::CatmullRom, 2.7, 3.3}}) {
        INFO(toString(c.interpolation));
        const double coarse = rmsError(tabulate(steps(0, 180, 5), steps(0, 360, 5), smoothOnSphere, c.interpolation));
        const double fine = rmsError(tabulate(steps(0, 180, 2.5), steps(0, 360, 2.5), smoothOnSphere, c.interpolation));
        const double order = std::log2(coarse / fine);
        CHECK(order >= c.lo);
        CHECK(order <= c.hi);
    }
}

TEST_CASE("at the same table, Catmull-Rom beats bilinear beats nearest on a smooth distribution", "[interpolation]") {
    const double nearest =
        rmsError(tabulate(steps(0, 180, 10), steps(0, 360, 10), smoothOnSphere, TableInterpolation::Nearest));
    const double bilinear =
        rmsError(tabulate(steps(0, 180, 10), steps(0, 360, 10), smoothOnSphere, TableInterpolation::Bilinear));
    const double cubic =
        rmsError(tabulate(steps(0, 180, 10), steps(0, 360, 10), smoothOnSphere, TableInterpolation::CatmullRom));
    CHECK(bilinear < nearest / 5);
    CHECK(cubic < bilinear / 5);
}
