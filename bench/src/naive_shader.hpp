#pragma once
// The naive baseline: the straightforward scalar loop over pixels and lights that a student writes
// after the lecture (GLM floats, std::pow, normalize, one thread), compiled like the rest.
#include <vector>

#include "lightlab/hit_buffer.hpp"

namespace lightlab::bench {

/// Whether the naive loop knows every light of the scene (it knows point, directional and spot).
bool naiveSupports(const Scene&);

/// Shades every covered pixel of the hit buffer into linear colours (total term, before the display
/// step). Background pixels get the background.
void shadeNaive(const Scene&, const HitBuffer&, std::vector<Color>& out);

}  // namespace lightlab::bench
