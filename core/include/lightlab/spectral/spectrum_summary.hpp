#pragma once
/// \file spectrum_summary.hpp
/// What `lightlab check SPECTRUM` prints: a light's chromaticity, CCT and colour rendering
/// (docs/spectral.md#check).
#include <string>
#include <vector>

#include "lightlab/spectral/colord_data.hpp"
#include "lightlab/spectral/colour_rendering.hpp"

namespace lightlab {

/// A light named on the command line: a CIE illuminant's name (D65), `blackbody:T` (T in kelvin), or a
/// CGATS file (.sp) with one set. InputError for anything else, naming the argument.
Spectrum spectrumFromArgument(const std::string& argument, const ColordData& data);
/// Whether `argument` is a spectrum's name rather than a file (an illuminant name or blackbody:T).
bool isSpectrumName(const std::string& argument);

struct SpectrumSummary {
    Chromaticity xy5, xy1;      ///< at 5 nm (the step of CIE's tables) and at the 1 nm reference
    CctResult cct1;             ///< at the 1 nm reference
    ColourRendering rendering;  ///< at 5 nm (CIE 13.3), with its own CCT
};
/// x, y at 5 and 1 nm, the CCT at 1 nm, the colour rendering at 5 nm (CIE 13.3).
SpectrumSummary summarizeSpectrum(const Spectrum& light, const ColordData& data);
/// The summary as lines of text (x, y, CCT, Duv, DC, Ra, R1 ... R14).
std::vector<std::string> summaryLines(const SpectrumSummary& summary);

}  // namespace lightlab
