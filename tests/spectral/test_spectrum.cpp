// Spectrum: linear interpolation between samples, end values held outside, invalid samples refused.
#include <cmath>
#include <stdexcept>

#include "lightlab/spectral/blackbody.hpp"
#include "lightlab/spectral/spectrum.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

TEST_CASE("a spectrum is linear between its samples and keeps its end values outside them", "[spectrum]") {
    const Spectrum s({400, 500, 700}, {1, 3, 0});
    CHECK(s.at(400) == 1);
    CHECK(s.at(450) == Approx(2));
    CHECK(s.at(500) == 3);
    CHECK(s.at(650) == Approx(0.75));
    CHECK(s.at(700) == 0);
    CHECK(s.at(300) == 1);  // held, docs/spectral.md#spectrum
    CHECK(s.at(800) == 0);
    CHECK(s.at(std::nan("")) == 1);  // never NaN
    CHECK_FALSE(s.coversVisibleRange());
    CHECK(Spectrum({380, 780}, {1, 1}).coversVisibleRange());
    CHECK(s.scaled(2).at(450) == Approx(4));
}

TEST_CASE("a spectrum refuses fewer than two samples and non-increasing or non-finite wavelengths and values",
          "[spectrum]") {
    CHECK_THROWS_AS(Spectrum({500}, {1}), std::invalid_argument);
    CHECK_THROWS_AS(Spectrum({500, 500}, {1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(Spectrum({500, 400}, {1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(Spectrum({400, 500}, {1, INFINITY}), std::invalid_argument);
    CHECK_THROWS_AS(Spectrum({400, NAN}, {1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(Spectrum({400, 500}, {1}), std::invalid_argument);
}

TEST_CASE("Planck's law: Wien's displacement law and the ratio of two wavelengths", "[spectrum][planck]") {
    // The maximum of the spectral exitance lies at λ_max = b / T with Wien's constant
    // b = 2.897771955e-3 m·K (CODATA 2018): at 5000 K, 579.55 nm.
    const double T = 5000, peak = 2.897771955e-3 / T * 1e9;
    CHECK(planckRelative(peak, T) > planckRelative(peak - 1, T));
    CHECK(planckRelative(peak, T) > planckRelative(peak + 1, T));
    CHECK(planckRelative(560, T) == Approx(1.0));
    // Planck by hand at 400 nm, 3000 K: (560/400)^5 (e^{c2/(560e-9·3000)} - 1) / (e^{c2/(400e-9·3000)} - 1).
    const double c2 = 1.438776877e-2;
    const double expected =
        std::pow(560.0 / 400.0, 5) * std::expm1(c2 / (560e-9 * 3000)) / std::expm1(c2 / (400e-9 * 3000));
    CHECK(planckRelative(400, 3000) == Approx(expected).epsilon(1e-12));
    const Spectrum bb = blackbodySpectrum(3000);
    CHECK(bb.firstNm() == 360);
    CHECK(bb.lastNm() == 830);
    CHECK_THROWS_AS(blackbodySpectrum(-5), std::invalid_argument);
    CHECK_THROWS_AS(blackbodySpectrum(NAN), std::invalid_argument);
}
