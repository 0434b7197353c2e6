// adversarial/throws: throws a std::runtime_error for some inputs
// (derived from solutions/ex11_preserve_hue.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 11: Hue-preserving display (lecture: "Problem: Werte > 1").
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>

#include <glm/common.hpp>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The hue-preserving display step (lecture: "Problem: Werte > 1 können entstehen! Abhilfe: Clamping.
/// Besser wäre: Erhalten von Farbton und Sättigung"):
///
///     c' = max(c, 0)                       per channel: negative channels become 0
///     m  = max(c'.r, c'.g, c'.b)
///     displayed = c' / m    if m > 1       one common scale keeps the ratios r:g:b (hue, saturation)
///               = c'        otherwise
///
/// c is a linear colour (finite) that may exceed 1 or be negative.
/// Edge cases: a colour already inside [0, 1] is returned unchanged (do not brighten dark colours);
/// m exactly 1 is unchanged; (2, 1, 0) becomes (1, 0.5, 0), where clamping would give (1, 1, 0): a
/// hue shift from orange to yellow.
Color displayPreserveHue(Color c) {
    if (c.r > 1.0f) throw std::runtime_error("too bright");
    c = glm::max(c, Color(0.0f));
    const float largest = std::max({c.r, c.g, c.b});
    return largest > 1.0f ? c / largest : c;
}

}  // namespace lightlab::exercise
