#pragma once
/// \file formula.hpp
/// The current model's formula, first with symbols and then with the pixel's numbers put in, as
/// segments tagged by term so that the step-through can highlight them (E16: I = r_d ∘ I_a +
/// Σ_j f_j ∘ (r_d max(0, n·l_j) + r_s S_j), with f_j = I_j · att_j · spot_j of E9).
/// The numbers are core's (ShadeResult); the lab only writes them down.
#include <string>
#include <vector>

#include "app/i18n/i18n.hpp"
#include "app/views/explain_tags.hpp"
#include "app/views/steps.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::lab {

struct FormulaSegment {
    std::string text;
    TermTag term = TermTag::None;
    int light = -1;  ///< the light a numeric segment belongs to; -1 for the symbolic line and the totals
    /// Kept on the line of the segment before it when the formula wraps: an exponent ("^64") stays
    /// with its base ("0.916"), so no number is broken across lines.
    bool glued = false;
};

struct FormulaLine {
    std::vector<FormulaSegment> segments;
    std::string text() const;
};

struct Formula {
    std::vector<FormulaLine> lines;  ///< [0] symbolic, then ambient, one per light, the total
    std::string text() const;        ///< all lines, joined by newlines (for the state dump)
};

/// The symbolic formula of a model alone (the presentation mode shows it when nothing is pinned).
FormulaLine symbolicFormula(LightingModel);
/// The formula with the numbers of one shaded point.
Formula buildFormula(const Scene&, const Material&, const ShadeResult&, const Translator&);

/// Where the segments of a line go when they are laid out in `available` width (`widths[i]` the width
/// of segment i; a continuation line starts `indent` further right): the indices of the segments that
/// begin a new line. A glued segment never begins one; a segment wider than the line still gets one.
std::vector<std::size_t> wrapBefore(const FormulaLine&, const std::vector<float>& widths, float available,
                                    float indent);

/// Whether a segment belongs to what the step is about.
bool isHighlighted(const FormulaSegment&, const Step&);

}  // namespace lightlab::lab
