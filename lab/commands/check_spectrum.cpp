// lightlab check SPECTRUM: a light's chromaticity, CCT and colour rendering (docs/spectral.md#check).
#include "check_spectrum.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "lightlab/errors.hpp"
#include "lightlab/spectral/spectrum_summary.hpp"

namespace lightlab::cli {

bool isSpectrumArgument(const std::string& argument) {
    if (argument.size() >= 3) {
        std::string ext = argument.substr(argument.size() - 3);
        for (char& c : ext) c = char(std::tolower((unsigned char)c));
        if (ext == ".sp") return true;
    }
    std::error_code ec;
    return isSpectrumName(argument) && !std::filesystem::exists(argument, ec);
}

int checkSpectrum(const std::string& argument) {
    const ColordData data = ColordData::open();
    const Spectrum light = spectrumFromArgument(argument, data);
    SpectrumSummary summary;
    try {
        summary = summarizeSpectrum(light, data);
    } catch (const std::invalid_argument& e) {
        throw InputError(argument, "", std::string("has no colour rendering index: ") + e.what());
    }
    std::cout << argument << ": ok: a spectrum from " << light.firstNm() << " to " << light.lastNm() << " nm, "
              << light.size() << " samples\n";
    for (const auto& line : summaryLines(summary)) std::cout << "  " << line << "\n";
    return 0;
}

}  // namespace lightlab::cli
