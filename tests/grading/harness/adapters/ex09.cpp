// Exercise program for ex09: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex09_*.cpp): nTheta nPhi theta[nTheta] phi[nPhi] values[nPhi*nTheta] theta phi -> value
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    IntensityTable table;
    const int nTheta = read.integer(), nPhi = read.integer();
    table.thetaDeg = read.floats(std::size_t(nTheta));
    table.phiDeg = read.floats(std::size_t(nPhi));
    table.values = read.floats(std::size_t(nTheta) * std::size_t(nPhi));
    const float theta = read.scalar(), phi = read.scalar();
    put(out, tableLookup(table, theta, phi));
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex09", runCase); }
