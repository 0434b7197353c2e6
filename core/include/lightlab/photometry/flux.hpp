#pragma once
/// \file flux.hpp
/// Luminous flux of a goniometric table: Φ = ∫ I(ω) dω over the sphere (lm when I is in cd).
#include "lightlab/lights/goniometric_table.hpp"

namespace lightlab {

/// Φ of the table (E23) as its interpolation reads it, exactly for nearest and bilinear: each cell's
/// integral of the interpolant against the solid-angle element (sin θ dθ dφ for type C, cos V dV dH
/// for types A and B) in closed form. Catmull-Rom (clamped ≥ 0) is integrated per cell by 8 × 8-point
/// Gauss-Legendre quadrature. Zero outside the table's angles.
double luminousFlux(const GoniometricTable&);

/// The same integral by brute force: the midpoint rule on an nTheta × nPhi grid of directions of the
/// light's frame, through GoniometricTable::sample (the path the renderer uses). An independent check.
double luminousFluxByQuadrature(const GoniometricTable&, int nTheta = 1440, int nPhi = 1440);

}  // namespace lightlab
