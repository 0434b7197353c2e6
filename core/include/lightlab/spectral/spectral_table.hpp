#pragma once
/// \file spectral_table.hpp
/// Spectra from a CGATS file (cgats_file.hpp): each data set is one spectrum, named by its SAMPLE_ID
/// (or SAMPLE_NAME) field or "set N"; its wavelengths come from the SPEC_<nm> field names, checked
/// against SPECTRAL_START_NM, SPECTRAL_END_NM and SPECTRAL_BANDS where the file gives them
/// (docs/spectral.md#data). Bad values are an InputError naming the file, the line, the field and the
/// value: a value that is not a number or not finite, a negative value where the use forbids it,
/// wavelengths that do not increase, a single sample, a range that does not cover 380-780 nm.
#include <string>
#include <vector>

#include "lightlab/spectral/cgats_file.hpp"
#include "lightlab/spectral/spectrum.hpp"

namespace lightlab {

/// What the spectra are for: it decides whether negative values are allowed and how messages name them.
enum class SpectrumUse {
    Emission,        ///< a light's spectral power: values >= 0, not all 0
    Reflectance,     ///< a surface's spectral reflectance factor: values >= 0
    ColourMatching,  ///< colour-matching functions: values >= 0
    Basis            ///< basis functions such as the daylight S1, S2: any sign
};

struct NamedSpectrum {
    std::string name;
    Spectrum spectrum;
    int line = 0;  ///< where its set starts in the file
};

/// Every set of the file as a spectrum.
std::vector<NamedSpectrum> spectraFromCgats(const CgatsFile& file, SpectrumUse use);

/// Checks samples given in any other way (for example inline in a scene file): the same rules as for a
/// file. `file` and `field` name them in messages (`lights[0].spectrum`).
Spectrum checkedSpectrum(std::vector<double> wavelengthsNm, std::vector<double> values, SpectrumUse use,
                         const std::string& file, const std::string& field);

}  // namespace lightlab
