#pragma once
// Scenes for the tests of the estimator beyond the local model (docs/global.md), each with the facts
// its closed form needs.
#include "lightlab/scene.hpp"

namespace global_testing {

/// A camera inside a closed box of 4 × 4 × 4 whose walls all have the grey albedo rho and emit the
/// radiance emitted (E40), no lights: the white furnace. Every pixel sees a wall.
inline lightlab::Scene furnaceBox(double rho, double emitted, int bounces, int size = 8) {
    lightlab::Scene scene;
    scene.width = scene.height = size;
    scene.camera.position = {0.3, -0.2, 0.5};
    scene.camera.target = {1, 0.4, -1};
    scene.camera.fovDeg = 90;
    lightlab::Box box;
    box.center = {0, 0, 0};
    box.size = {4, 4, 4};
    lightlab::Material m;
    m.diffuse = lightlab::Color::gray(rho);
    m.specular = {0, 0, 0};
    scene.objects.push_back({"room", box, m});
    lightlab::global::GlobalSettings g;
    g.shadows = true;
    g.bounces = bounces;
    g.ambient = false;
    g.surfaceEmission = lightlab::Color::gray(emitted);
    scene.global = g;
    return scene;
}

}  // namespace global_testing
