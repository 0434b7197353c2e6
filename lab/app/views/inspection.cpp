#include "app/views/inspection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/views/spectrum_view.hpp"

namespace lightlab::lab {

std::optional<SurfacePointT<double>> surfacePointOf(const Scene& scene, const Pin& pin) {
    if (!pin.hit.hit() || std::size_t(pin.hit.object) >= scene.objects.size()) return std::nullopt;
    return SurfacePointT<double>{pin.hit.position, pin.hit.normal, scene.objects[std::size_t(pin.hit.object)].material};
}

std::optional<ShadeResult> inspectPin(const Scene& scene, const Pin& pin) {
    const auto point = surfacePointOf(scene, pin);
    if (!point) return std::nullopt;
    // A scene with spectra is shaded per wavelength (E34): the inspector shows that model's colours.
    if (auto spectral = spectralShadeResult(scene, *point, pin.hit.object)) return spectral;
    return shadeExplained(scene, *point);
}

double degreesFromCosine(double c) { return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi; }

double phiDegrees(const ShadeResult& result, const LightTerms& terms) { return incidenceAngleDeg(result, terms); }

double thetaDegrees(const ShadeResult& result, const LightTerms& terms) { return specularAngleDeg(result, terms); }

double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace lightlab::lab
