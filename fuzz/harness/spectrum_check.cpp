// fuzz_spectrum's property: any bytes as a CGATS spectral file (docs/spectral.md#data), then its spectra
// for every use, and the colour of each against the CIE observer (fuzz_checks.hpp).
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_checks.hpp"
#include "lightlab/spectral/cgats_file.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/spectral_table.hpp"

namespace fuzzcheck {

using namespace lightlab;

namespace {

const char* kFileName = "fuzz.sp";

[[noreturn]] void fail(const std::string& what) { throw Violation(what); }

/// The 5 nm observer from colord's data, or null where colord-data is not installed (then only the
/// reader's properties are checked).
const SampledObserver* observer() {
    static const std::unique_ptr<SampledObserver> o = []() -> std::unique_ptr<SampledObserver> {
        try {
            return std::make_unique<SampledObserver>(ColordData::open().cmf(), BandWidth::Nm5);
        } catch (const std::exception&) {
            return nullptr;
        }
    }();
    return o.get();
}

bool finite(const Xyz& c) { return std::isfinite(c.X) && std::isfinite(c.Y) && std::isfinite(c.Z); }

/// What a spectrum the reader accepted promises (spectrum.hpp, spectral_table.hpp).
void checkSpectrum(const NamedSpectrum& s, SpectrumUse use) {
    const Spectrum& sp = s.spectrum;
    if (sp.size() < 2) fail("spectrum '" + s.name + "' has fewer than two samples");
    if (!sp.coversVisibleRange()) fail("spectrum '" + s.name + "' does not cover 380-780 nm");
    for (std::size_t i = 0; i < sp.size(); ++i) {
        if (!std::isfinite(sp.wavelengthsNm()[i]) || !std::isfinite(sp.values()[i])) fail("a sample is not finite");
        if (i > 0 && !(sp.wavelengthsNm()[i] > sp.wavelengthsNm()[i - 1])) fail("wavelengths do not increase");
        if (use != SpectrumUse::Basis && sp.values()[i] < 0) fail("a negative value was accepted");
    }
    for (double nm : {0.0, 379.5, 380.0, 555.5, 780.0, 1e9, -1e300, double(NAN)})
        if (!std::isfinite(sp.at(nm))) fail("at(" + std::to_string(nm) + ") is not finite");
    const SampledObserver* o = observer();
    if (!o || use != SpectrumUse::Emission) return;
    // A light the reader accepted has power in 380-780 nm; its XYZ (Y = 100), x, y and sRGB are finite.
    // Values near the largest double may overflow the sums: then the light is rejected, not NaN.
    Xyz xyz;
    try {
        xyz = lightXyz(sp, *o);
    } catch (const std::invalid_argument&) {
        return;
    }
    if (!finite(xyz) || std::abs(xyz.Y - 100) > 1e-9) fail("lightXyz not finite or Y != 100");
    const Chromaticity c = chromaticity(xyz);
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) fail("chromaticity not finite");
    const LinearRgb rgb = linearSrgbFromXyz(xyz);
    if (!std::isfinite(rgb.r) || !std::isfinite(rgb.g) || !std::isfinite(rgb.b)) fail("linear sRGB not finite");
    Xyz grey;
    try {
        grey = surfaceXyz(Spectrum({380, 780}, {0.5, 0.5}), sp, *o);
    } catch (const std::invalid_argument&) {
        fail("a light whose XYZ is finite gives no XYZ for a grey under it");
    }
    if (!finite(grey) || std::abs(grey.Y - 50) > 1e-6) fail("a grey of 0.5 under the light does not have Y = 50");
}

}  // namespace

void checkSpectrumText(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    CgatsFile file;
    try {
        file = parseCgats(bytes, kFileName);
    } catch (const std::exception& e) {
        requireClearInputError(e, kFileName);
        return;
    }
    for (const auto& set : file.sets)
        if (set.size() != file.fields.size()) fail("a set does not have one value per field");
    for (SpectrumUse use : {SpectrumUse::Emission, SpectrumUse::Reflectance, SpectrumUse::Basis}) {
        std::vector<NamedSpectrum> spectra;
        try {
            spectra = spectraFromCgats(file, use);
        } catch (const std::exception& e) {
            requireClearInputError(e, kFileName);
            continue;
        }
        if (spectra.size() != file.sets.size()) fail("not one spectrum per set");
        for (const auto& s : spectra) checkSpectrum(s, use);
    }
}

}  // namespace fuzzcheck
