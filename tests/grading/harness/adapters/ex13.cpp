// Exercise program for ex13: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex13_*.cpp): center edgeU edgeV radiance twoSided k jitter[2k²] x n rd -> colour
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    RectangleLight light;
    light.center = read.vec3();
    light.edgeU = read.vec3();
    light.edgeV = read.vec3();
    light.radiance = read.vec3();
    light.twoSided = read.flag();
    const int k = read.integer();
    const std::vector<float> jitter = read.floats(2 * std::size_t(k) * std::size_t(k));
    const Vec3 x = read.vec3(), n = read.vec3();
    const Color rd = read.vec3();
    put(out, areaLightDiffuse(light, k, jitter, x, n, rd));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex13", runCase); }
