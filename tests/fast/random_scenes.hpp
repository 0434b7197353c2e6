#pragma once
// Randomised scenes for the agreement tests: every light type the fast path shades with SIMD, in
// every configuration its plan distinguishes (attenuation or none, cones up to 180°, exponent 0,
// integer and fractional exponents, lights switched off or black), every model, viewer, projection
// and display step, on spheres, planes and boxes with specular colours zero or not.
#include <random>

#include "lightlab/scene.hpp"

namespace lightlab::fast::testing {

class SceneDice {
public:
    explicit SceneDice(unsigned seed) : rng_(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool chance(double p) { return uniform(0, 1) < p; }
    Vec3 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    Vec3 direction() {
        for (;;) {
            const Vec3 v = vec(-1, 1);
            const double len = glm::length(v);
            if (len > 0.2 && len <= 1) return v / len;
        }
    }
    Color color(double hi) { return {uniform(0, hi), uniform(0, hi), uniform(0, hi)}; }
    /// An exponent as a scene might have one: 0, a small or large integer, or a fraction.
    double exponent() {
        switch (integer(0, 4)) {
            case 0: return 0;
            case 1: return integer(1, 9);
            case 2: return integer(10, 300);
            case 3: return std::round(uniform(0.2, 120) * 100) / 100;
            default: return 32;
        }
    }
    Attenuation attenuation() {
        Attenuation a;
        if (chance(0.3)) return a;  // none
        a.constant = chance(0.2) ? 0 : uniform(0.2, 2);
        a.linear = chance(0.3) ? 0 : uniform(0, 0.5);
        a.quadratic = uniform(0, 0.3);
        if (a.constant == 0 && a.linear == 0 && a.quadratic == 0) a.constant = 1;
        return a;
    }

    Light light(int index) {
        Light light;
        light.name = "light" + std::to_string(index);
        const int kind = integer(0, 2);
        if (kind == 0) {
            light.source = DirectionalLight{direction(), color(0.6)};
        } else if (kind == 1) {
            light.source = PointLight{vec(-4, 4), color(1.5), attenuation()};
        } else {
            SpotLight s;
            s.position = vec(-4, 4);
            // Aim near the scene's centre, so that cones cross the objects.
            s.axis = glm::normalize(vec(-0.7, 0.7) - s.position);
            s.cutoffDeg = chance(0.15) ? 180 : uniform(5, 120);
            s.exponent = exponent();
            s.intensity = color(1.5);
            s.attenuation = attenuation();
            light.source = s;
        }
        if (chance(0.05)) light.enabled = false;
        return light;
    }

    SceneObject object(int index) {
        SceneObject o;
        o.name = "object" + std::to_string(index);
        const int kind = integer(0, 2);
        if (kind == 0)
            o.shape = Sphere{vec(-1, 1), uniform(0.4, 1.3)};
        else if (kind == 1)
            o.shape = Plane{Vec3(0, uniform(-1.5, -0.5), 0), direction(), chance(0.5) ? 0.0 : uniform(1, 3)};
        else
            o.shape = Box{vec(-1, 1), vec(0.4, 1.6)};
        o.material.diffuse = color(1);
        o.material.specular = chance(0.25) ? Color(0, 0, 0) : color(1);
        o.material.shininess = exponent();
        return o;
    }

    Scene scene() {
        Scene s;
        const int model = integer(0, 2);
        s.model = model == 0 ? LightingModel::Lambert : model == 1 ? LightingModel::Phong : LightingModel::BlinnPhong;
        s.display = chance(0.5) ? DisplayMode::Clamp : DisplayMode::PreserveHue;
        s.ambient = chance(0.3) ? Color(0, 0, 0) : color(0.2);
        s.background = color(0.2);
        s.camera.position = direction() * uniform(5, 9);
        s.camera.target = vec(-0.3, 0.3);
        s.camera.fovDeg = uniform(25, 50);
        s.camera.orthoHeight = uniform(3, 6);
        s.camera.projection = chance(0.25) ? Projection::Orthographic : Projection::Perspective;
        s.camera.viewer = chance(0.35) ? ViewerMode::Infinite : ViewerMode::Local;
        const int lights = integer(1, 7);
        for (int j = 0; j < lights; ++j) s.lights.push_back(light(j));
        const int objects = integer(1, 3);
        for (int k = 0; k < objects; ++k) s.objects.push_back(object(k));
        return s;
    }

private:
    std::mt19937 rng_;
};

}  // namespace lightlab::fast::testing
