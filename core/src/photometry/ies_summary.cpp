#include "lightlab/photometry/ies_summary.hpp"

#include <cstdio>

#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_table.hpp"

namespace lightlab {

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}
std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n') c = ' ';
    return s;
}
}  // namespace

IesFluxSummary summarizeFlux(const IesFile& f) {
    IesFluxSummary s;
    s.integratedLumens = luminousFlux(goniometricTableFromIes(f));
    s.declaredLampLumens = f.declaredLampLumens();
    const std::size_t nV = f.verticalDeg.size();
    for (std::size_t i = 0; i < f.candela.size(); ++i) {
        const double c = f.candela[i] * f.candelaScale();
        if (c > s.peakCandela) {
            s.peakCandela = c;
            s.peakVerticalDeg = f.verticalDeg[i % nV];
            s.peakHorizontalDeg = f.horizontalDeg[i / nV];
        }
    }
    return s;
}

std::string iesHeadline(const IesFile& f) {
    const char* type = f.photometricType == 1 ? "C" : f.photometricType == 2 ? "B" : "A";
    return "IES " + std::string(toString(f.edition)) + ", photometric type " + type + ", " +
           std::to_string(f.verticalDeg.size()) + " vertical x " + std::to_string(f.horizontalDeg.size()) +
           " horizontal angles";
}

std::vector<std::string> iesFacts(const IesFile& f) {
    std::vector<std::string> lines;
    // 1986 files have no keywords: their first free-text line names the luminaire.
    const bool labels = f.edition == IesEdition::LM63_1986 && !f.freeText.empty();
    std::string luminaire = oneLine(f.keyword("LUMINAIRE").value_or(labels ? f.freeText.front() : "(not named)"));
    std::string maker;
    if (auto m = f.keyword("MANUFAC")) maker = oneLine(*m);
    if (auto c = f.keyword("LUMCAT")) maker += (maker.empty() ? "" : ", ") + oneLine(*c);
    lines.push_back("luminaire:        " + luminaire + (maker.empty() ? "" : " (" + maker + ")"));

    const GoniometricTable t = goniometricTableFromIes(f);
    lines.push_back("symmetry:         " + describe(symmetryOf(f)) + ", unfolded to " +
                    std::to_string(t.thetaDeg.size()) + " x " + std::to_string(t.phiDeg.size()));
    lines.push_back(format("angles:           vertical %g° to %g°, ", f.verticalDeg.front(), f.verticalDeg.back()) +
                    format("horizontal %g° to %g°", f.horizontalDeg.front(), f.horizontalDeg.back()));
    if (f.absolutePhotometry())
        lines.push_back("lamps:            " + std::to_string(f.lampCount) +
                        " (absolute photometry: lumens per lamp -1, the candela values are the luminaire's own)");
    else if (f.lumensPerLamp == 0)
        lines.push_back("lamps:            " + std::to_string(f.lampCount) +
                        " (relative photometry, but 0 lumens per lamp: no lamp rating given)");
    else
        lines.push_back("lamps:            " + std::to_string(f.lampCount) +
                        format(" x %g lm = %g lm (relative photometry)", f.lumensPerLamp, f.declaredLampLumens()));
    std::string multipliers =
        format("candela x %g (multiplier) x %g (ballast factor)", f.candelaMultiplier, f.ballastFactor);
    if (f.edition == IesEdition::LM63_1986 || f.edition == IesEdition::LM63_1991 || f.edition == IesEdition::LM63_1995)
        multipliers += format(" x %g (ballast-lamp photometric factor)", f.thirdFactor);
    lines.push_back("multipliers:      " + multipliers + format(" = x %g", f.candelaScale()));

    const IesFluxSummary flux = summarizeFlux(f);
    lines.push_back(format("peak intensity:   %.6g cd at vertical %g°, ", flux.peakCandela, flux.peakVerticalDeg) +
                    format("horizontal %g°", flux.peakHorizontalDeg));
    std::string fluxLine =
        format("luminous flux:    %.1f lm integrated (bilinear table, exact)", flux.integratedLumens);
    if (flux.declaredLampLumens > 0)
        fluxLine += format(", %.1f %% of the %g lamp lumens declared", 100 * flux.ratio(), flux.declaredLampLumens);
    else
        fluxLine += f.absolutePhotometry() ? "; no lamp lumens to compare (absolute photometry)"
                                           : "; the file declares no lamp lumens";
    lines.push_back(fluxLine);
    const bool hasOpening = f.width != 0 || f.length != 0 || f.height != 0;
    lines.push_back("luminous opening: " + f.luminousOpening() +
                    (f.unitsType == 1 && hasOpening ? " (converted from feet)" : ""));
    if (f.inputWatts > 0)
        lines.push_back(format("input power:      %g W (luminaire efficacy %.1f lm/W)", f.inputWatts,
                               flux.integratedLumens / f.inputWatts));
    if (f.tilt.kind == IesTilt::Kind::None) {
        lines.push_back("tilt:             none (TILT=NONE)");
    } else {
        std::string tilt = "tilt:             " + std::to_string(f.tilt.anglesDeg.size()) + " angles from " +
                           format("%g° to %g°", f.tilt.anglesDeg.front(), f.tilt.anglesDeg.back()) +
                           ", lamp-to-luminaire geometry " + std::to_string(f.tilt.lampToLuminaireGeometry);
        tilt += f.tilt.kind == IesTilt::Kind::Include ? " (TILT=INCLUDE)" : " (from " + f.tilt.fileName + ")";
        lines.push_back(tilt);
    }
    for (const auto& w : f.warnings) lines.push_back("warning: " + w);
    return lines;
}

}  // namespace lightlab
