// Exercise program for ex12: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex12_*.cpp): p -> q
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    put(out, blinnPhongExponentMatchingPhong(read.scalar()));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex12", runCase); }
