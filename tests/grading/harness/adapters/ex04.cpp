// Exercise program for ex04: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex04_*.cpp): n l e rs I p -> colour
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 n = read.vec3(), l = read.vec3(), e = read.vec3();
    const Color rs = read.vec3(), I = read.vec3();
    const float p = read.scalar();
    put(out, phongSpecular(n, l, e, rs, I, p));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex04", runCase); }
