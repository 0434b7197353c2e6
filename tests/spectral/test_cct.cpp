// Correlated colour temperature against CIE's values and blackbodies.
#include "lightlab/spectral/blackbody.hpp"
#include "lightlab/spectral/correlated_colour_temperature.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

namespace {
CctResult cctOf(const Spectrum& s, BandWidth band = BandWidth::Nm1) {
    const SampledObserver o(test::colord().cmf(), band);
    return correlatedColourTemperature(uv1960(lightXyz(s, o)), o);
}
}  // namespace

TEST_CASE("illuminant A: CCT 2856 K within 1 K and on the locus", "[cct][published]") {
    // CIE 15:2004: A is a Planckian radiator of 2856 K (2848 K with the old c2 = 1.435e-2 m·K; with
    // today's c2 that is 2848 · 1.438777 / 1.435 = 2855.5 K).
    const CctResult r = cctOf(test::colord().illuminant("A"));
    CHECK(r.kelvin == Approx(2856).margin(1.0));
    CHECK(std::abs(r.duv) < 1e-4);
    CHECK(r.inRange);
}

TEST_CASE("D65 and D50: CCT 6504 K and 5003 K within 3 K", "[cct][published]") {
    // CIE 15:2004: D65 has a CCT of about 6504 K, D50 of about 5003 K (6500 and 5000 K times 1.4388/1.4380).
    CHECK(cctOf(test::colord().illuminant("D65"), BandWidth::Nm5).kelvin == Approx(6504).margin(3));
    CHECK(cctOf(test::colord().illuminant("D50"), BandWidth::Nm5).kelvin == Approx(5003).margin(3));
}

TEST_CASE("a blackbody at 6504 K has D65's CCT and blackbodies from 1500 to 50000 K come back to 0.01 %", "[cct]") {
    const double d65 = cctOf(test::colord().illuminant("D65")).kelvin;
    CHECK(cctOf(blackbodySpectrum(6504)).kelvin == Approx(d65).margin(5));
    for (double t : {1500.0, 2000.0, 2856.0, 4000.0, 6504.0, 10000.0, 25000.0, 50000.0}) {
        INFO(t);
        const CctResult r = cctOf(blackbodySpectrum(t));
        CHECK(r.kelvin == Approx(t).epsilon(1e-4));
        CHECK(std::abs(r.duv) < 1e-6);
    }
}

TEST_CASE("Duv: positive above the locus and negative below it - far off the locus is out of range", "[cct]") {
    const SampledObserver o(test::colord().cmf(), BandWidth::Nm5);
    const Uv p = planckianUv(4000, o);
    CHECK(correlatedColourTemperature({p.u, p.v + 0.01}, o).duv > 0);
    CHECK(correlatedColourTemperature({p.u, p.v - 0.01}, o).duv < 0);
    CHECK_FALSE(correlatedColourTemperature({0.6, 0.35}, o).inRange);  // redder than any blackbody of 1000 K
}
