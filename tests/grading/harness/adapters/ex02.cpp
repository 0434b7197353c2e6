// Exercise program for ex02: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex02_*.cpp): n l rd Ia I -> colour
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 n = read.vec3(), l = read.vec3();
    const Color rd = read.vec3(), Ia = read.vec3(), I = read.vec3();
    put(out, ambientPlusDiffuse(n, l, rd, Ia, I));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex02", runCase); }
