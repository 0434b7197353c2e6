// A course's program built against LightLab as a subproject: loads a lecture preset by name (found
// in LightLab's scenes/, not the parent's) and shades one point with core's explained path (E16).
#include <iostream>

#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"

int main() {
    const lightlab::Scene scene = lightlab::loadScene(lightlab::presetPath("phong-table"));
    lightlab::SurfacePointT<double> point{{0, 0, 1}, {0, 0, 1}, scene.objects.at(0).material};
    const auto result = lightlab::shadeExplained(scene, point);
    std::cout << "phong-table at (0,0,1): total " << result.total.r << " " << result.total.g << " " << result.total.b
              << "\n";
    return 0;
}
