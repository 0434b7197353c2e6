// From IES data to the light's table: every type C symmetry unfolded to the full circle, the C-angle
// direction in the scene, and types B and A in the light's frame.
#include <cmath>
#include <numbers>

#include "lightlab/lights/goniometric_light.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;

namespace {

/// A type C file with the given horizontal angles; the candela value at (row h, vertical v) is
/// 100·(h + 1) + v, so every row is distinguishable.
IesFile typeC(const std::vector<double>& horizontal, std::vector<double> vertical = {0, 45, 90}) {
    std::string text = "IESNA:LM-63-2002\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\nTILT=NONE\n";
    text += "1 1000 1 " + std::to_string(vertical.size()) + " " + std::to_string(horizontal.size()) +
            " 1 2 0 0 0\n1 1 10\n";
    for (double v : vertical) text += std::to_string(v) + " ";
    text += "\n";
    for (double h : horizontal) text += std::to_string(h) + " ";
    text += "\n";
    for (std::size_t h = 0; h < horizontal.size(); ++h) {
        for (std::size_t v = 0; v < vertical.size(); ++v)
            text += std::to_string(100.0 * double(h + 1) + double(v)) + " ";
        text += "\n";
    }
    return parseIes(text, "synthetic.ies");
}

/// The table's value at IES angles (vertical V, horizontal C): the light frame's φ is 360° − C.
double atC(const GoniometricTable& t, double v, double c) { return t.sample(v, std::fmod(720.0 - c, 360.0)); }

}  // namespace

TEST_CASE("axial symmetry: one C-plane for every azimuth", "[ies][symmetry]") {
    const IesFile f = typeC({0});
    CHECK(symmetryOf(f) == IesSymmetry::Axial);
    const GoniometricTable t = goniometricTableFromIes(f);
    CHECK(t.phiDeg == std::vector<double>{0});
    for (double c : {0.0, 33.0, 190.0, 359.0}) CHECK(atC(t, 45, c) == 101);
}

TEST_CASE("quadrant symmetry: C 0-90 mirrored about the C0-C180 and C90-C270 planes", "[ies][symmetry]") {
    const IesFile f = typeC({0, 30, 90});  // rows 100, 200, 300
    CHECK(symmetryOf(f) == IesSymmetry::Quadrant);
    const GoniometricTable t = goniometricTableFromIes(f);
    CHECK(t.phiDeg.front() == 0);
    CHECK(t.phiDeg.back() == 360);
    CHECK(t.phiDeg.size() == 9);  // 0 30 90 150 180 210 270 330 360
    for (double c : {30.0, 150.0, 210.0, 330.0}) CHECK(atC(t, 0, c) == 200);
    for (double c : {90.0, 270.0}) CHECK(atC(t, 45, c) == 301);
    for (double c : {0.0, 180.0, 360.0}) CHECK(atC(t, 90, c) == 102);
    CHECK(atC(t, 0, 60) == Approx(250));   // halfway between C30 (200) and C90 (300)
    CHECK(atC(t, 0, 120) == Approx(250));  // its mirror image about C90
}

TEST_CASE("bilateral symmetry about C0-C180: C 0-180 mirrored to 180-360", "[ies][symmetry]") {
    const IesFile f = typeC({0, 60, 120, 180});
    CHECK(symmetryOf(f) == IesSymmetry::BilateralC0);
    const GoniometricTable t = goniometricTableFromIes(f);
    for (double c : {10.0, 60.0, 95.0, 150.0, 179.0}) CHECK(atC(t, 45, c) == Approx(atC(t, 45, 360 - c)));
    CHECK(atC(t, 0, 300) == 200);  // the mirror of C60
    CHECK(atC(t, 0, 240) == 300);  // the mirror of C120
}

TEST_CASE("bilateral symmetry about C90-C270: C 90-270 mirrored to the other half", "[ies][symmetry]") {
    const IesFile f = typeC({90, 135, 180, 225, 270});  // rows 100 … 500
    CHECK(symmetryOf(f) == IesSymmetry::BilateralC90);
    const GoniometricTable t = goniometricTableFromIes(f);
    for (double c : {100.0, 135.0, 200.0, 250.0}) CHECK(atC(t, 45, c) == Approx(atC(t, 45, 180 - c + 360)));
    CHECK(atC(t, 0, 45) == 200);   // the mirror of C135
    CHECK(atC(t, 0, 0) == 300);    // the mirror of C180
    CHECK(atC(t, 0, 315) == 400);  // the mirror of C225
}

TEST_CASE("no symmetry: C 0-360 as given; a missing 360° entry is taken equal to 0°", "[ies][symmetry]") {
    const IesFile full = typeC({0, 90, 180, 270, 360});
    CHECK(symmetryOf(full) == IesSymmetry::None);
    const GoniometricTable t = goniometricTableFromIes(full);
    CHECK(atC(t, 0, 90) == 200);
    CHECK(atC(t, 0, 270) == 400);
    CHECK(atC(t, 0, 315) == Approx(0.5 * (400 + 100)));  // between C270 and C360 (= C0)
    const IesFile open = typeC({0, 90, 180, 270});
    REQUIRE(open.warnings.size() == 1);
    CHECK(open.warnings[0].find("360") != std::string::npos);
    const GoniometricTable u = goniometricTableFromIes(open);
    CHECK(atC(u, 0, 315) == Approx(0.5 * (400 + 100)));
}

TEST_CASE("the C-angles turn counter-clockwise seen from above: C90 lies toward phi_zero x axis",
          "[ies][orientation]") {
    // A downlight (axis −y) whose C90 half shines 10× more than the rest; phi_zero = +x.
    const IesFile f = typeC({0, 90, 180, 270, 360});
    GoniometricLight g;
    g.position = {0, 3, 0};
    g.axis = {0, -1, 0};
    g.phiZero = {1, 0, 0};
    g.table = goniometricTableFromIes(f);
    // Seen from above (looking down −y with x to the right), counter-clockwise from +x is toward −z.
    const Vec3 c90 = glm::cross(g.phiZero, g.axis);
    CHECK(c90.z == Approx(-1.0));
    auto emitted = [&](const Vec3& toward) {
        return incidentAt(g, g.position + 3.0 * glm::normalize(toward)).emission;
    };
    CHECK(emitted({0, -1, -1}) == Approx(atC(g.table, 45, 90)));
    CHECK(emitted({0, -1, -1}) == Approx(201));  // C90 row, 45°
    CHECK(emitted({0, -1, 1}) == Approx(401));   // C270 row
    CHECK(emitted({1, -1, 0}) == Approx(101));   // C0 row
    CHECK(emitted({-1, -1, 0}) == Approx(301));  // C180 row
}

TEST_CASE("type B: the beam along the axis, V toward phi_zero, H toward axis x phi_zero", "[ies][typeB]") {
    // data/ies/mdl_typeB_test.ies: V −90, 90; H −90 … 90; values 0.1 … 1.0 (row by row).
    const GoniometricTable t = goniometricTableFromIes(loadIes(lightlab::test::iesPath("mdl_typeB_test.ies")));
    REQUIRE(t.system == PhotometricSystem::TypeB);
    double v = 0, h = 0;
    t.tableCoordinates(0, 0, v, h);  // along the axis: the beam centre
    CHECK(v == Approx(0).margin(1e-12));
    CHECK(h == Approx(0).margin(1e-12));
    CHECK(t.sample(0, 0) == Approx(0.55));  // H 0 row (0.5 at V −90, 0.6 at V 90), halfway
    t.tableCoordinates(90, 0, v, h);        // toward phi_zero: the pole V = 90°
    CHECK(v == Approx(90));
    CHECK(t.sample(90, 0) == Approx(0.6));
    t.tableCoordinates(90, 90, v, h);  // toward axis × phi_zero: H = 90°, V = 0
    CHECK(v == Approx(0).margin(1e-12));
    CHECK(h == Approx(90));
    CHECK(t.sample(90, 90) == Approx(0.95));
    CHECK(t.sample(90, 270) == Approx(0.15));  // H = −90°
    CHECK(t.sample(180, 0) == 0.0);            // straight back: H = 180°, outside the data
    CHECK_FALSE(t.contains(180, 0));
}

TEST_CASE("type A is type B turned 90 degrees about the beam axis", "[ies][typeA]") {
    auto file = [](int type, const char* h) {
        std::string text =
            "IESNA:LM-63-2002\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\nTILT=NONE\n1 -1 1 3 2 ";
        text += std::to_string(type) + " 2 0 0 0\n1 1 10\n-90 0 90\n" + h + "\n1 2 3 4 5 6\n";
        return parseIes(text, "ab.ies");
    };
    const GoniometricTable b = goniometricTableFromIes(file(2, "0 90"));
    const GoniometricTable a = goniometricTableFromIes(file(3, "0 90"));
    REQUIRE(a.system == PhotometricSystem::TypeA);
    CHECK(symmetryOf(file(2, "0 90")) == IesSymmetry::LateralAB);
    // Lateral symmetry: H 0–90 is mirrored to −90–0.
    CHECK(b.phiDeg == std::vector<double>{-90, 0, 90});
    // Turning the direction by 90° about the axis (φ → φ + 90°) maps type B's reading onto type A's.
    for (double theta : {10.0, 40.0, 75.0})
        for (double phi : {0.0, 30.0, 100.0, 200.0}) CHECK(a.sample(theta, phi + 90) == Approx(b.sample(theta, phi)));
}

TEST_CASE("the table holds candela x multiplier x ballast factor", "[ies][table]") {
    const std::string text =
        "IESNA:LM-63-2002\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\nTILT=NONE\n"
        "1 1000 1.5 2 1 1 2 0 0 0\n0.9 1 10\n0 90\n0\n200 100\n";
    const GoniometricTable t = goniometricTableFromIes(parseIes(text, "m.ies"), 0, TableInterpolation::Nearest);
    CHECK(t.interpolation == TableInterpolation::Nearest);
    CHECK(t.sample(0, 0) == Approx(200 * 1.5 * 0.9));
    CHECK(t.sample(90, 123) == Approx(100 * 1.5 * 0.9));
    CHECK(t.sample(120, 0) == 0.0);  // above the data (a downlight): nothing
}
