#pragma once
/// \file vector_field.hpp
/// The vectors l, e, r, h of one light on a grid of surface points across the view, so that one
/// picture shows what a single pin cannot: l converging toward a point light or parallel for a
/// directional one (E3/E4), e converging toward a local viewer or parallel for an infinite one (E5),
/// and h = (l + e)/|l + e| the same everywhere when both light and eye are at infinity (E13).
/// Every vector comes from core (tracePixel, eyeDirection, shadeOneLight); nothing is computed here
/// but the grid. Drawing is in ui/vector_field_overlay.cpp.
#include <vector>

#include "lightlab/scene.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::lab {

struct FieldPoint {
    int px = 0, py = 0;  ///< the scene pixel (scene.width × scene.height) the point was traced through
    Point3 x{0, 0, 0};
    Vec3 n{0, 0, 1}, e{0, 0, 1}, l{0, 0, 1}, r{0, 0, 1}, h{0, 0, 1};
    bool front = false;  ///< n·l > 0: the light reaches the front of the surface
};

struct VectorField {
    int light = -1;  ///< the light whose l, r, h are shown (-1: the scene has none)
    int columns = 0, rows = 0;
    std::vector<FieldPoint> points;  ///< the grid points that lie on a surface (background ones are left out)
};

/// Trace `columns` × `rows` pixel centres spread evenly over the scene's image and take the vectors of
/// light `light` at each surface point. The grid is clamped to 1…40 in each direction.
VectorField sampleVectorField(const Scene&, int light, int columns, int rows);

/// The largest angle in degrees between the h of any two points of the field (0 for fewer than two
/// points): 0 up to rounding for a directional light and an infinite viewer.
double largestHalfVectorSpreadDeg(const VectorField&);

}  // namespace lightlab::lab
