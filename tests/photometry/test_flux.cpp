// Luminous flux Φ = ∫ I dω: closed forms of simple distributions, and the exact per-cell weights
// against brute-force quadrature through GoniometricTable::sample (an independent path).
#include <cmath>
#include <filesystem>
#include <numbers>

#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kPi = std::numbers::pi;

namespace {
GoniometricTable axialTable(const std::vector<double>& theta, const std::vector<double>& values, TableInterpolation i) {
    GoniometricTable t;
    t.thetaDeg = theta;
    t.phiDeg = {0};
    t.values = values;
    t.interpolation = i;
    return t;
}
}  // namespace

TEST_CASE("an isotropic table radiates 4 pi times its intensity", "[flux]") {
    for (auto i : {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        CHECK(luminousFlux(axialTable({0, 30, 90, 180}, {5, 5, 5, 5}, i)) == Approx(4 * kPi * 5).epsilon(1e-12));
        GoniometricTable full;
        full.thetaDeg = {0, 60, 120, 180};
        full.phiDeg = {0, 45, 180, 360};
        full.values.assign(16, 2.0);
        full.interpolation = i;
        CHECK(luminousFlux(full) == Approx(8 * kPi).epsilon(1e-12));
    }
}

TEST_CASE("a linear falloff from 1 at 0 to 0 at 90 degrees radiates 2 pi - 4", "[flux]") {
    // Φ = 2π ∫_0^{π/2} (1 − 2θ/π) sin θ dθ = 2π (1 − 2/π) by hand.
    CHECK(luminousFlux(axialTable({0, 90}, {1, 0}, TableInterpolation::Bilinear)) ==
          Approx(2 * kPi - 4).epsilon(1e-12));
    // Nearest: 1 up to 45°, 0 beyond: Φ = 2π (1 − cos 45°).
    CHECK(luminousFlux(axialTable({0, 90}, {1, 0}, TableInterpolation::Nearest)) ==
          Approx(2 * kPi * (1 - std::sqrt(0.5))).epsilon(1e-12));
}

TEST_CASE("a Lambertian emitter I0 cos theta tabulated at 1 degree radiates pi I0", "[flux]") {
    std::vector<double> theta, values;
    for (int d = 0; d <= 90; ++d) {
        theta.push_back(d);
        values.push_back(1000 * std::cos(d * kPi / 180));
    }
    for (auto i : {TableInterpolation::Bilinear, TableInterpolation::CatmullRom})
        CHECK(luminousFlux(axialTable(theta, values, i)) == Approx(1000 * kPi).epsilon(1e-4));
}

TEST_CASE("exact flux weights agree with brute-force quadrature for every real file and interpolation",
          "[flux][real]") {
    for (const auto& entry : std::filesystem::directory_iterator(lightlab::test::iesDir())) {
        if (entry.path().extension() != ".ies" ||
            entry.path().filename().string().find("format_error") != std::string::npos)
            continue;
        const IesFile f = loadIes(entry.path().string());
        for (auto i : {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
            INFO(entry.path().filename().string() << " " << toString(i));
            const GoniometricTable t = goniometricTableFromIes(f, 0, i);
            const double exact = luminousFlux(t);
            // The midpoint rule (on a grid that does not line up with the table's angles) converges like
            // h² on smooth tables and like h across steps — nearest's jumps, the edge of a type B table's
            // front hemisphere: measured below 4.1e-3 there and below 5e-5 elsewhere.
            const bool steps = i == TableInterpolation::Nearest || t.system != PhotometricSystem::TypeC;
            CHECK(luminousFluxByQuadrature(t, 707, 709) == Approx(exact).epsilon(steps ? 6e-3 : 2e-4));
        }
    }
}

TEST_CASE("type B flux uses the cos V element: it equals the quadrature over the light frame", "[flux][typeB]") {
    const GoniometricTable t = goniometricTableFromIes(loadIes(lightlab::test::iesPath("mdl_typeB_test.ies")));
    // The table is bilinear: I = 0.55 + 0.4 H/90° + 0.05 V/90° over H, V in [−90°, 90°] (the front hemisphere).
    const double exact = luminousFlux(t);
    CHECK(luminousFluxByQuadrature(t, 1440, 1440) == Approx(exact).epsilon(3e-3));
    // With dω = cos V dV dH the odd terms integrate to 0: Φ = 0.55 · ∫cos V dV · ∫dH = 0.55 · 2 · π.
    CHECK(exact == Approx(0.55 * 2 * kPi).epsilon(1e-9));
}
