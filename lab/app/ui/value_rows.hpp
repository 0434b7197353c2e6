#pragma once
/// \file value_rows.hpp
/// The inspector's table as data: one row per number of ShadeResult (vectors, dot products, angles,
/// attenuation, spot factor, per-light diffuse and specular, ambient, totals, skip reasons). The
/// Values tab draws these rows; the state dump writes them, under the keys of `lightlab shade`'s
/// JSON ("n", "lights[0].n_dot_l", ...), so tests can compare the two number by number.
/// Student mode puts a second column next to these rows, matched by key.
#include <string>
#include <vector>

#include "app/i18n/i18n.hpp"
#include "app/state/lab_state.hpp"
#include "app/views/explain_tags.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::lab {

struct ValueRow {
    enum class Kind { Scalar, Angle, Vector, Colour, Text, Heading };
    std::string key;    ///< `lightlab shade` JSON key, "lights[j].name" for light fields
    std::string label;  ///< translated
    Kind kind = Kind::Scalar;
    std::vector<double> values;  ///< 1 (scalar, angle) or 3 (vector, colour)
    std::string text;            ///< Text rows (skip reasons), or a note
    VectorTag vector = VectorTag::None;
    int light = -1;
    std::string tooltip;  ///< the formula of the row (translated)
    /// Student mode's second column (student_panel.cpp): how this value compares with core's.
    enum class Mark { None, Same, Differs, FirstDifference, Core } mark = Mark::None;
};

std::vector<ValueRow> valueRows(const Scene&, const Pin&, const ShadeResult&, const Translator&);

}  // namespace lightlab::lab
