#pragma once
/// \file colord_data.hpp
/// The CIE tables from the Debian package colord-data (docs/spectral.md#data): the CIE 1931 2°
/// colour-matching functions, the CIE illuminants, the test-colour samples of CIE 13.3 and the daylight
/// basis functions S0, S1, S2. The folder is found at run time: the environment variable
/// LIGHTLAB_COLORD_DIR, else /usr/share/colord. A missing folder or file is an InputError that says
/// which and how to get it.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "lightlab/spectral/spectral_table.hpp"
#include "lightlab/spectral/spectrum.hpp"

namespace lightlab {

/// x̄(λ), ȳ(λ), z̄(λ) of the CIE 1931 standard colorimetric observer (2°).
struct ColourMatchingFunctions {
    Spectrum x, y, z;
};

/// The CIE daylight basis functions (docs/spectral.md#daylight): S(λ) = S0 + M1 S1 + M2 S2.
struct DaylightBasis {
    Spectrum s0, s1, s2;
};

/// The folder holding colord's cmf/, illuminant/ and ref/ folders: $LIGHTLAB_COLORD_DIR or
/// /usr/share/colord. Throws InputError when it does not exist.
std::filesystem::path colordDataDir();

/// The names cieIlluminant() knows: A, D50, D65, E, F1 ... F12.
const std::vector<std::string>& cieIlluminantNames();
/// The names testColourSample() knows: TCS01 ... TCS14.
const std::vector<std::string>& testColourSampleNames();
/// Whether `name` is one of cieIlluminantNames() (upper or lower case).
bool isCieIlluminantName(std::string_view name);

/// The data, read from one folder. Every table is read and checked when the object is made.
class ColordData {
public:
    /// colordDataDir().
    static ColordData open();
    static ColordData openAt(const std::filesystem::path& dir);

    const std::filesystem::path& dir() const { return dir_; }
    const ColourMatchingFunctions& cmf() const { return cmf_; }
    const DaylightBasis& daylight() const { return daylight_; }
    /// TCS01 ... TCS14, in that order (reflectance factors).
    const std::vector<NamedSpectrum>& testColourSamples() const { return tcs_; }

    /// The relative spectral power of a CIE illuminant by name (A, D65, F11, upper or lower case),
    /// read from illuminant/CIE-<name>.sp. An unknown name is an InputError listing the known ones.
    Spectrum illuminant(std::string_view name) const;
    /// TCS01 ... TCS14 by name (also TCS1 ... TCS14).
    const Spectrum& testColourSample(std::string_view name) const;

private:
    std::filesystem::path dir_;
    ColourMatchingFunctions cmf_;
    DaylightBasis daylight_;
    std::vector<NamedSpectrum> tcs_;
};

}  // namespace lightlab
