// Exercise program for ex08: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex08_*.cpp): axis l cutoffDeg exponent -> spot
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 axis = read.vec3(), l = read.vec3();
    const float cutoffDeg = read.scalar(), exponent = read.scalar();
    put(out, spotFactor(axis, l, cutoffDeg, exponent));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex08", runCase); }
