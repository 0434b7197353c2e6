#pragma once
// Shared by the tests of spectra in scenes: small scenes written as JSON, shaded at one point.
#include <string>

#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::test {

/// A Lambert scene: one directional light (shining along -direction, so l = direction) with the given
/// extra light fields, one sphere with the given material fields, no ambient light unless given.
inline std::string oneLightScene(const std::string& lightFields, const std::string& materialFields,
                                 const std::string& direction = "[0, 0, 1]", const std::string& extra = "") {
    return R"({"model": "lambert", "camera": {"position": [0, 0, 8]},
      "lights": [{"type": "directional", "direction": )" +
           direction + ", " + lightFields + R"(}],
      "objects": [{"shape": "sphere", "center": [0, 0, 0], "radius": 1, "material": {)" +
           materialFields + "}}]" + extra + "}";
}

/// E34 at the sphere's front point (0, 0, 1), n = (0, 0, 1), seen from the camera on +z.
inline SpectralShade shadeFront(const Scene& scene) {
    const SpectralFrame frame(scene);
    const Scene geometric = geometricScene(scene);
    const SurfacePointT<double> point{{0, 0, 1}, {0, 0, 1}, geometric.objects[0].material};
    return shadeSpectral(frame, shadeExplained(geometric, point), 0);
}

}  // namespace lightlab::test
