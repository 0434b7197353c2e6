// Exercise 11: Hue-preserving display (docs/equations.md#e19).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>

#include <glm/common.hpp>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The hue-preserving display step (E19):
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
    throw NotImplemented("ex11", "set negative channels to 0, then divide by the largest channel if it exceeds 1");
}

}  // namespace lightlab::exercise
