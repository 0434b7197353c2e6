// Exercise program for ex10: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex10_*.cpp): n e rd rs shininess model(0 Lambert, 1 Phong, 2 Blinn-Phong) Ia count (l f)*count -> colour
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 n = read.vec3(), e = read.vec3();
    Material material;
    material.diffuse = read.vec3();
    material.specular = read.vec3();
    material.shininess = read.scalar();
    const int model = read.integer();
    const Color Ia = read.vec3();
    std::vector<LightAtPoint> lights(std::size_t(read.integer()));
    for (LightAtPoint& light : lights) {
        light.l = read.vec3();
        light.delivered = read.vec3();
    }
    const Model m = model == 0 ? Model::Lambert : (model == 1 ? Model::Phong : Model::BlinnPhong);
    put(out, shadeAllLights(n, e, material, m, Ia, lights));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex10", runCase); }
