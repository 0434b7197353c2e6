// What `lightlab check SPECTRUM` reports (spectrum_summary.hpp, docs/spectral.md#check).
#include "lightlab/spectral/spectrum_summary.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "lightlab/errors.hpp"
#include "lightlab/spectral/blackbody.hpp"

namespace lightlab {

namespace {
constexpr std::string_view kBlackbody = "blackbody:";

bool startsWithBlackbody(const std::string& a) {
    if (a.size() < kBlackbody.size()) return false;
    for (std::size_t i = 0; i < kBlackbody.size(); ++i)
        if (std::tolower((unsigned char)a[i]) != kBlackbody[i]) return false;
    return true;
}

std::string format(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}
}  // namespace

bool isSpectrumName(const std::string& argument) {
    return isCieIlluminantName(argument) || startsWithBlackbody(argument);
}

Spectrum spectrumFromArgument(const std::string& argument, const ColordData& data) {
    if (isCieIlluminantName(argument)) return data.illuminant(argument);
    if (startsWithBlackbody(argument)) {
        std::string t = argument.substr(kBlackbody.size());
        if (!t.empty() && (t.back() == 'K' || t.back() == 'k')) t.pop_back();
        double kelvin = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), kelvin);
        if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(kelvin) || kelvin < 1000 ||
            kelvin > 100000) {
            std::string problem = "'";
            problem += argument.substr(kBlackbody.size());
            problem += "' is not a temperature from 1000 to 100000 K; expected blackbody:T such as blackbody:2856";
            throw InputError(argument, "temperature", problem);
        }
        return blackbodySpectrum(kelvin);
    }
    std::vector<NamedSpectrum> sets = spectraFromCgats(loadCgats(argument), SpectrumUse::Emission);
    if (sets.size() != 1)
        throw InputError(argument, "NUMBER_OF_SETS",
                         std::to_string(sets.size()) + " spectra in the file; expected one light");
    return sets[0].spectrum;
}

SpectrumSummary summarizeSpectrum(const Spectrum& light, const ColordData& data) {
    SpectrumSummary s;
    const SampledObserver reference(data.cmf(), BandWidth::Nm1), tabulation(data.cmf(), BandWidth::Nm5);
    const Xyz xyz1 = lightXyz(light, reference);
    s.xy1 = chromaticity(xyz1);
    s.xy5 = chromaticity(lightXyz(light, tabulation));
    s.cct1 = correlatedColourTemperature(uv1960(xyz1), reference);
    s.rendering = colourRendering(light, data, BandWidth::Nm5);
    return s;
}

std::vector<std::string> summaryLines(const SpectrumSummary& s) {
    const ColourRendering& r = s.rendering;
    std::vector<std::string> lines;
    lines.push_back("chromaticity (CIE 1931 2°): x " + format("%.5f", s.xy5.x) + ", y " + format("%.5f", s.xy5.y) +
                    " at 5 nm; x " + format("%.5f", s.xy1.x) + ", y " + format("%.5f", s.xy1.y) + " at 1 nm");
    lines.push_back("correlated colour temperature: " + format("%.1f", s.cct1.kelvin) + " K at 1 nm (" +
                    format("%.1f", r.cct.kelvin) + " K at 5 nm), Duv " + format("%+.4f", s.cct1.duv));
    lines.push_back(std::string("colour rendering (CIE 13.3, 5 nm): reference ") +
                    (r.daylightReference ? "CIE daylight" : "blackbody") + ", DC " + format("%.4f", r.dc) +
                    (r.dc < kCri133MaxDc ? " (below 0.0054)" : " (above 0.0054: Ra is not meaningful, CIE 13.3)"));
    lines.push_back("Ra " + format("%.1f", r.ra));
    std::string ri;
    for (std::size_t i = 0; i < r.special.size(); ++i) {
        ri += (i == 0 ? "" : (i == 7 ? "\n" : "  ")) + std::string("R") + std::to_string(i + 1) + " " +
              format("%.1f", r.special[i]);
    }
    std::size_t nl = ri.find('\n');
    lines.push_back(ri.substr(0, nl));
    lines.push_back(ri.substr(nl + 1));
    return lines;
}

}  // namespace lightlab
