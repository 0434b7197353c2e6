#pragma once
/// \file view_camera.hpp
/// Camera moves of the 3D view (orbit around the target, zoom) and where light gizmos sit and how
/// dragging moves them. Pure view geometry on core's Camera; no lighting.
#include "lightlab/scene.hpp"

namespace lightlab::lab {

/// Turn the camera around its target: yaw about the camera's up vector, pitch about its right axis
/// (kept 2° away from the poles so that up stays valid).
void orbitCamera(Camera&, double yawDeg, double pitchDeg);
/// Move the camera toward (factor < 1) or away from (factor > 1) its target; the distance stays in
/// [0.05, 1000]. Orthographic cameras scale their visible height instead.
void zoomCamera(Camera&, double factor);

/// Where a light's gizmo is drawn: its position; for a directional light a point on the line from
/// the camera's target toward the light, at a distance that keeps it in view.
Point3 gizmoAnchor(const Camera&, const Light&);

/// The world point under image position (px, py) (pixels of a width × height image) at the same
/// depth along the camera's forward axis as `reference`.
Point3 pointUnderPixelAtDepthOf(const Camera&, double px, double py, int width, int height, const Point3& reference);

/// Drag a light so that its gizmo lands under image position (px, py): positions move parallel to
/// the image plane; a directional light turns so that its anchor lands there.
void dragLightToPixel(Scene&, int lightIndex, double px, double py, int width, int height);

}  // namespace lightlab::lab
