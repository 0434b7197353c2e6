// Exercise program for ex07: unpacks one case and calls the student's function.
// Input layout (the grader's checks write the same, grader/checks/ex07_*.cpp): position I kc kl kq x -> l distance attenuation delivered
#include "harness.hpp"
#include "lightlab_exercise/exercises.hpp"

namespace {
using namespace lightlab::exercise;
using lightlab::grading::harness::InputReader;
using lightlab::grading::harness::put;

void runCase(const std::vector<double>& in, std::vector<double>& out) {
    InputReader read(in);
    const Vec3 position = read.vec3();
    const Color I = read.vec3();
    Attenuation attenuation;
    attenuation.constant = read.scalar();
    attenuation.linear = read.scalar();
    attenuation.quadratic = read.scalar();
    const Vec3 x = read.vec3();
    const PointLightIncident incident = pointLightIncident(position, I, attenuation, x);
    put(out, incident.l);
    put(out, incident.distance);
    put(out, incident.attenuation);
    put(out, incident.delivered);
}
}  // namespace

int main(int argc, char** argv) { return lightlab::grading::harness::runHarness(argc, argv, "ex07", runCase); }
