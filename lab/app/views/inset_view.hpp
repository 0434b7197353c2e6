#pragma once
/// \file inset_view.hpp
/// The 3D view's inset: the pinned point's unit vectors n, e, l, r, h seen from the side, with a view
/// of its own (yaw and pitch relative to the main camera). With a local viewer e points at the main
/// camera, so the main view can only show it as a dot; seen from 90° aside it has its full length.
/// Orthographic view geometry only.
#include <glm/vec2.hpp>

#include "lightlab/camera.hpp"

namespace lightlab::lab {

struct InsetView {
    Vec3 forward{0, 0, -1};  ///< the inset's viewing direction (unit)
    Vec3 right{1, 0, 0}, up{0, 1, 0};
};

/// The main camera's viewing direction turned by `yawDeg` about the camera's up vector, then tilted
/// by `pitchDeg` (clamped to ±85°) about the turned right vector.
InsetView insetView(const Camera&, double yawDeg, double pitchDeg);

/// A direction in the inset's picture plane: (right, up) components, y up.
glm::dvec2 projectInset(const InsetView&, const Vec3& direction);

}  // namespace lightlab::lab
