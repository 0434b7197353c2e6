#pragma once
/// \file light_plots.hpp
/// Data for the Light tab's plots of a spot light and a goniometric light: the spot's falloff
/// cos^n α with its cutoff Θ (E7), with the pinned point's α marked, and the goniometric table's own
/// sample directions on the polar diagram's section. Every value comes from core (incidentAt of the
/// spot, GoniometricTable::sample); nothing is computed here but where to ask.
#include <optional>
#include <vector>

#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::lab {

struct FalloffSample {
    double alphaDeg = 0;
    double factor = 0;  ///< core's spot factor in that direction: cos^n α inside the cone, 0 outside
};

struct SpotFalloff {
    int light = -1;
    double exponent = 0, cutoffDeg = 0;
    double alphaMaxDeg = 0;              ///< the plot's range: 0 … alphaMaxDeg
    std::vector<FalloffSample> samples;  ///< α from 0 to alphaMaxDeg in equal steps
    std::optional<double> pinAlphaDeg;   ///< α of the pinned point (from core's cosAlpha), if a pin is on a surface
    std::optional<double> pinFactor;     ///< the spot factor core computed there
};

/// The spot light the Light tab shows: the selected light if it is one, else the first; -1 if none.
int shownSpotLight(const Scene&, int selectedLight);

/// The falloff of spot light `light` (a SpotLight) at `count` ≥ 2 angles, and the pin's α if `pin` is given.
SpotFalloff spotFalloff(const Scene&, int light, const ShadeResult* pin, int count);

/// A table entry's direction on the polar diagram's section (the plane through the axis containing
/// the light-frame half-planes φ and φ + 180°).
struct TableMark {
    double angleDeg = 0;        ///< signed as in PolarPoint: θ on the φ side, −θ on the φ + 180° side
    double intensity = 0;       ///< the table (as the renderer samples it) in that direction
    bool onTablePlane = false;  ///< the half-plane is one of the table's φ entries: the value is a table entry
};

/// The directions θ_k of the table's θ entries on both half-planes of the section φ (type C tables;
/// for types A and B, whose entries lie on other curves, the result is empty).
std::vector<TableMark> tableMarks(const GoniometricTable&, double phiDeg);

}  // namespace lightlab::lab
