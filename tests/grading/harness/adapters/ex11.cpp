// Exercise program for ex11: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex11_*.cpp): c -> displayed
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    put(out, displayPreserveHue(read.vec3()));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex11", runCase); }
