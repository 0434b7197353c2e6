#pragma once
/// \file ies_summary.hpp
/// What `lightlab check FILE.ies` prints (and the lab can show): the file's photometric facts with
/// its integrated luminous flux next to the lamp lumens it declares.
#include <string>
#include <vector>

#include "lightlab/photometry/ies_file.hpp"

namespace lightlab {

struct IesFluxSummary {
    double integratedLumens = 0;    ///< Φ = ∫ I dω of the table (bilinear, exact; multipliers applied)
    double declaredLampLumens = 0;  ///< lamps × lumens per lamp (0: absolute photometry or not given)
    double peakCandela = 0;         ///< the largest table value (multipliers applied)
    double peakVerticalDeg = 0, peakHorizontalDeg = 0;  ///< where it is, in the file's angles
    /// integratedLumens / declaredLampLumens (the luminaire's light output ratio), 0 if not declared.
    double ratio() const { return declaredLampLumens > 0 ? integratedLumens / declaredLampLumens : 0.0; }
};
IesFluxSummary summarizeFlux(const IesFile&);

/// The first line ("IES LM-63-2002, photometric type C, 37 vertical x 73 horizontal angles") and the
/// labelled facts that follow, one per line, warnings last.
std::string iesHeadline(const IesFile&);
std::vector<std::string> iesFacts(const IesFile&);

}  // namespace lightlab
