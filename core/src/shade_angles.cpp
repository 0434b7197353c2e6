#include "lightlab/shade_angles.hpp"

#include <numbers>

namespace lightlab {

double degreesBetween(const Vec3& a, const Vec3& b) { return angleBetween(a, b) * 180.0 / std::numbers::pi; }

double incidenceAngleDeg(const ShadeResult& result, const LightTermsT<double>& terms) {
    return degreesBetween(result.n, terms.l);
}

double specularAngleDeg(const ShadeResult& result, const LightTermsT<double>& terms) {
    return result.model == LightingModel::BlinnPhong ? degreesBetween(result.n, terms.h)
                                                     : degreesBetween(terms.r, result.e);
}

}  // namespace lightlab
