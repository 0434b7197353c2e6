#pragma once
// Whether the fast path (core/src/fast, target lightlab_fast) is built into this test program, and
// making sure it is registered (registerPixelShader(ShadingImpl::Fast, ...)) before it is measured.
// lightlab_fast defines LIGHTLAB_HAVE_FAST for whoever links it (tests/stress/CMakeLists.txt does, when it exists).
#include "lightlab/render.hpp"

namespace stress {

/// True when this program was built with the fast path (whether or not it registered itself).
bool fastPathBuilt();
/// Calls the fast path's registration where it needs one; afterwards hasPixelShader(Fast) tells.
void enableFastPathIfBuilt();

}  // namespace stress
