// Exercise program for ex05: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex05_*.cpp): l e n -> h
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 l = read.vec3(), e = read.vec3(), n = read.vec3();
    put(out, halfVector(l, e, n));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex05", runCase); }
