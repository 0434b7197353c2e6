// The hidden checks: more edge cases and more seeds than the visible ones. Gradescope shows their
// results after the due date; `tests/grading/export-handout` leaves this folder out of the student
// handout, and the grader built from a handout reports them as "not in this copy".
// Keep them in the spirit of the visible ones: the same contracts (the exercises' doc comments),
// other numbers, and a few corners the visible cases do not name.
#include <cmath>

#include <glm/geometric.hpp>

#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

bool hiddenChecksAvailable() { return true; }

std::vector<std::uint64_t> hiddenSeeds() { return {0x51ED5EEDull, 977, 31337}; }

std::vector<Case> hiddenEdgeCases(const std::string& id) {
    const dvec3 up(0, 0, 1), x(1, 0, 0), y(0, 1, 0);
    if (id == "ex01")
        return {cases::lambert("hidden: light 89° from the normal", up, fromZenith(89), {1, 1, 1}, {1, 1, 1}),
                cases::lambert("hidden: light 91° from the normal", up, fromZenith(91), {1, 1, 1}, {1, 1, 1},
                               "a light just behind the surface gives black"),
                cases::lambert("hidden: bright light", y, glm::normalize(dvec3(0.1, 1, 0.3)), {0.5, 0.5, 0.5},
                               {20, 10, 5})};
    if (id == "ex02")
        return {cases::ambientDiffuse("hidden: light straight below", up, -up, {0.3, 0.6, 0.9}, {0.2, 0.2, 0.2},
                                      {1, 1, 1}, "the ambient term remains when the light is behind the surface"),
                cases::ambientDiffuse("hidden: black surface", up, up, {0, 0, 0}, {0.5, 0.5, 0.5}, {1, 1, 1})};
    if (id == "ex03")
        return {cases::reflection("hidden: light straight below: r = -n", up, -up),
                cases::reflection("hidden: oblique normal", glm::normalize(dvec3(1, 1, 1)), x)};
    if (id == "ex04")
        return {
            cases::phong("hidden: p = 1", up, fromZenith(30), rotate(fromZenith(-30), y, 15), {1, 1, 1}, {1, 1, 1}, 1),
            cases::phong("hidden: non-integer p = 2.5, r·e < 0", up, fromZenith(30), fromZenith(85), {1, 1, 1},
                         {1, 1, 1}, 2.5, "r·e < 0 gives 0 (and never NaN: pow of a negative base)"),
            cases::phong("hidden: light behind, p = 0", up, fromZenith(100), fromZenith(-30), {1, 1, 1}, {1, 1, 1}, 0,
                         "no specular from a light behind the surface, even with p = 0")};
    if (id == "ex05")
        return {cases::halfVectorOpposite("hidden: l = -e, n tilted", glm::normalize(dvec3(0.2, -0.7, 0.4)),
                                          glm::normalize(dvec3(1, 1, 1))),
                cases::halfVectorOpposite("hidden: l = -e = -n", -up, up,
                                          "n ∥ l and l = −e: any unit vector perpendicular to l"),
                cases::halfVector("hidden: l and e 179° apart", x, rotate(-x, up, 1), up)};
    if (id == "ex06")
        return {cases::blinnPhong("hidden: q = 1", up, fromZenith(50), fromZenith(-10), {1, 1, 1}, {1, 1, 1}, 1),
                cases::blinnPhong("hidden: light behind, q = 0", up, fromZenith(100), fromZenith(-30), {1, 1, 1},
                                  {1, 1, 1}, 0, "no specular from a light behind the surface, even with q = 0")};
    if (id == "ex07")
        return {cases::pointLight("hidden: kc = 0, kl = 0, kq = 2 at d = 0.25", {0, 0.25, 0}, {1, 1, 1}, {0, 0, 2},
                                  {0, 0, 0}),
                cases::pointLight("hidden: light at the point, with falloff", {-2, 3, 4}, {5, 5, 5}, {0, 0, 1},
                                  {-2, 3, 4}, "a light exactly at x: distance 0, delivered black, never NaN or Inf")};
    if (id == "ex08")
        return {cases::spot("hidden: Θ = 90°, α = 89°", -up, rotate(up, y, 89), 90, 1),
                cases::spot("hidden: Θ = 180°, n = 3, straight behind", -up, -up, 180, 3),
                cases::spot("hidden: non-integer n = 1.5, α = 30°", -up, rotate(up, y, 30), 60, 1.5)};
    if (id == "ex09")
        return {cases::table("hidden: θ = 0 at the first entry", {0, 90, 180}, {0}, {3, 2, 1}, 0, 123),
                cases::table("hidden: φ = 0 exactly, two-column table", {0, 60, 120}, {0, 180, 360},
                             {1, 2, 3, 4, 5, 6, 1, 2, 3}, 60, 0),
                cases::table("hidden: θ range up to 180", {0, 90, 180}, {0, 120, 240, 360},
                             {1, 1, 1, 2, 0, 2, 3, 3, 0, 1, 1, 1}, 135, 200)};
    if (id == "ex10")
        return {cases::fullModel("hidden: all lights behind", up, up, {1, 1, 1}, {1, 1, 1}, 10, 1, {0.1, 0.2, 0.3},
                                 {{fromZenith(100), {1, 1, 1}}, {fromZenith(-95), {1, 1, 1}}},
                                 "lights behind the surface add nothing: only the ambient term"),
                cases::fullModel("hidden: black specular colour", up, fromZenith(-20), {0.5, 0.5, 0.5}, {0, 0, 0}, 10,
                                 2, {0, 0, 0}, {{fromZenith(20), {1, 1, 1}}})};
    if (id == "ex11")
        return {cases::display("hidden: one channel far above 1", {100, 1, 0.5}),
                cases::display("hidden: just above 1", {1.25, 0.5, 0.125})};
    if (id == "ex12")
        return {cases::matchExponent("hidden: p = 2", 2), cases::matchExponent("hidden: p = 50", 50),
                cases::matchExponent("hidden: p = 0.75", 0.75)};
    if (id == "ex13")
        return {
            cases::areaLight("hidden: thin strip, centred samples", {0, 0, 1.5}, {3, 0, 0}, {0, -0.1, 0}, {1, 1, 1},
                             false, 7, {}, {0, 0, 0}, up, {1, 1, 1}),
            cases::areaLight("hidden: two-sided, seen from its back, k = 2", {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2},
                             true, 2, {0.1, 0.9, 0.7, 0.2, 0.4, 0.4, 0.95, 0.05}, {0, 0, 0}, up, {0.5, 0.5, 0.5})};
    if (id == "ex14")
        return {cases::spectralColourSamples("hidden: a single band where ȳ = 0", 5, {3}, {0.7}, {{0.2, 0, 0.9}},
                                             {10, 10, 10}, "S > 0, but ȳ = 0: no luminous power, so no colour"),
                cases::spectralColourSamples("hidden: two bands", 20, {1, 2}, {0.25, 0.75},
                                             {{0.3, 0.6, 0.1}, {1, 0.6, 0}}, {-5, 20, 40}),
                cases::spectralColour(
                    "hidden: blue light only, 1 nm", 1, [](double nm) { return nm < 480 ? 2.0 : 0.0; },
                    [](double nm) { return nm < 450 ? 0.9 : 0.3; }, {12, 5, 60})};
    return {};
}

}  // namespace lightlab::grading
