// The formulas of lighting_terms.hpp, display.hpp and lights/incident.hpp compiled once for double
// (the explained path) and float (the fast path): a student handout ships core as a library with
// declaration-only forms of these headers (docs/grading.md#the-handout-without-core-source), and
// its code calls these instances.
#include "lightlab/display.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

#define LIGHTLAB_FORMULA_INSTANCES(Real)                                                               \
    template Real clampedDot<Real>(const Vec3T<Real>&, const Vec3T<Real>&);                            \
    template Real clampedCosine<Real>(Real);                                                           \
    template Real cosinePower<Real>(const Vec3T<Real>&, const Vec3T<Real>&, Real);                     \
    template Vec3T<Real> reflectAboutNormal<Real>(const Vec3T<Real>&, const Vec3T<Real>&);             \
    template Vec3T<Real> halfVector<Real>(const Vec3T<Real>&, const Vec3T<Real>&, const Vec3T<Real>&); \
    template Real lambertFactor<Real>(Real);                                                           \
    template Real phongSpecularFactor<Real>(Real, const Vec3T<Real>&, const Vec3T<Real>&, Real);       \
    template Real blinnPhongSpecularFactor<Real>(Real, const Vec3T<Real>&, const Vec3T<Real>&, Real);  \
    template bool insideSpotCone<Real>(const Vec3T<Real>&, const Vec3T<Real>&, double);                \
    template Real spotFactor<Real>(const Vec3T<Real>&, const Vec3T<Real>&, double, Real);              \
    template Real attenuationFactor<Real>(const Attenuation&, Real);                                   \
    template ColorT<Real> applyDisplay<Real>(DisplayMode, ColorT<Real>);                               \
    template IncidentT<Real> incidentTowardPosition<Real>(const Point3&, const Attenuation&, const Vec3T<Real>&);

LIGHTLAB_FORMULA_INSTANCES(double)
LIGHTLAB_FORMULA_INSTANCES(float)
#undef LIGHTLAB_FORMULA_INSTANCES

}  // namespace lightlab
