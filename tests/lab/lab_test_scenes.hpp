#pragma once
// Small scenes with numbers that can be worked out by hand, for the lab's unit tests.
#include <cmath>
#include <numbers>

#include "lightlab/scene.hpp"

namespace lab_tests {

/// A unit sphere at the origin seen from +z; one directional light 60° from +z in the x-z plane
/// (so at the sphere's front point n = (0,0,1), n·l = cos 60° = 0.5).
inline lightlab::Scene sphereWithSun(lightlab::LightingModel model) {
    using namespace lightlab;
    Scene s;
    s.width = 64;
    s.height = 64;
    s.camera.position = {0, 0, 8};
    s.camera.target = {0, 0, 0};
    s.camera.fovDeg = 20;
    s.model = model;
    s.ambient = {0.1, 0.1, 0.1};
    const double a = 60 * std::numbers::pi / 180;
    Light sun;
    sun.name = "sun";
    sun.source = DirectionalLight{{std::sin(a), 0, std::cos(a)}, {1, 1, 1}};
    s.lights.push_back(sun);
    SceneObject ball;
    ball.name = "ball";
    ball.shape = Sphere{{0, 0, 0}, 1};
    ball.material.diffuse = {0.8, 0.8, 0.8};
    ball.material.specular = {0.5, 0.5, 0.5};
    ball.material.shininess = 10;
    s.objects.push_back(ball);
    return s;
}

}  // namespace lab_tests
