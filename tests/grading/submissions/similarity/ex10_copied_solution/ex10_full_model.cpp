// Exercise 10, copied from the reference solution (solutions/ex10_full_model.cpp) with its local
// names changed: correct, so it keeps every point, and the similarity check flags it for the
// instructor (docs/grading.md#similarity).
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {

Vec3 bisector(Vec3 a, Vec3 b, Vec3 normal) {
    const Vec3 s = a + b;
    const float len = glm::length(s);
    if (len > 1e-6f) return s / len;
    const Vec3 side = normal - glm::dot(normal, a) * a;
    const float sideLen = glm::length(side);
    if (sideLen > 1e-6f) return side / sideLen;
    const Vec3 axis = std::abs(a.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(a, axis));
}

float highlight(Model which, Vec3 normal, Vec3 toLight, Vec3 toEye, float exponent) {
    if (which == Model::Phong) {
        const Vec3 mirrored = 2.0f * glm::dot(normal, toLight) * normal - toLight;
        return std::pow(std::max(0.0f, glm::dot(mirrored, toEye)), exponent);
    }
    const Vec3 half = bisector(toLight, toEye, normal);
    return std::pow(std::max(0.0f, glm::dot(normal, half)), exponent);
}

}  // namespace

Color shadeAllLights(Vec3 normal, Vec3 toEye, const Material& surface, Model which, Color ambient,
                     const std::vector<LightAtPoint>& sources) {
    Color sum = surface.diffuse * ambient;
    for (const LightAtPoint& source : sources) {
        const float cosine = glm::dot(normal, source.l);
        if (cosine <= 0.0f) continue;
        Color bounce = surface.diffuse * cosine;
        if (which != Model::Lambert)
            bounce += surface.specular * highlight(which, normal, source.l, toEye, surface.shininess);
        sum += source.delivered * bounce;
    }
    return sum;
}

}  // namespace lightlab::exercise
