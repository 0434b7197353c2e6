// Exercise program for ex14: unpacks one case and calls the student's two functions.
// Input layout (the grader's checks write the same, grader/checks/ex14_*.cpp):
//   n bandNm light[n] reflectance[n] xBar[n] yBar[n] zBar[n] xyzIn -> lightY xyz linearSrgb(xyzIn)
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const std::size_t n = std::size_t(read.integer());
    const float bandNm = read.scalar();
    const std::vector<float> light = read.floats(n), reflectance = read.floats(n);
    ColourMatching cmf;
    cmf.xBar = read.floats(n);
    cmf.yBar = read.floats(n);
    cmf.zBar = read.floats(n);
    const Vec3 xyzIn = read.vec3();
    const SurfaceXyz surface = spectrumToXyz(light, reflectance, cmf, bandNm);
    put(out, surface.lightY);
    put(out, surface.xyz);
    put(out, xyzToLinearSrgb(xyzIn));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex14", runCase); }
