// Regression tests for problems the stress tests and fuzzers found in parts of core that other people
// own (docs/numerics.md, "Known issues"). Each is tagged [!mayfail] while it is open: its failure shows
// in the test output without failing ctest. When one is fixed, remove the tag (and set the matching
// flag in fuzz/harness/*_check.cpp), so that it guards the fix from then on.
#include <catch2/catch.hpp>

#include "lightlab/scene_io.hpp"
#include "stress_support.hpp"

using namespace stress;

TEMPLATE_TEST_CASE("goniometric light: I · attenuation · table value beyond the type's range saturates, never NaN",
                   "[stress][known-issue][goniometric]", float, double) {
    using Real = TestType;
    // From a valid scene file: a table value of 1e30 (double: 1e300), kc = 0, the light 1e-15 above the
    // point, so the attenuation is capped at 1e30. core/src/lights/goniometric_light.cpp multiplied
    // I · (attenuation · emission) unsaturated: ∞, and the green channel (I = 0 there) was 0 · ∞ = NaN.
    // Found by fuzz_shading; fixed (the scalar factor saturates first, like the point and spot lights).
    const std::string value = std::is_same_v<Real, float> ? "1e30" : "1e300";
    const Scene scene = parseScene(R"({"lights": [{"type": "goniometric", "position": [0, 0, 1e-15], "axis": [0, 0, -1],
        "intensity": [1, 0, 0], "attenuation": [0, 0, 1],
        "table": {"theta_deg": [0, 90, 180], "phi_deg": [0], "values": [[)" +
                                       value + ", " + value + ", " + value + R"(]]}}],
        "objects": [{"shape": "sphere"}]})",
                                   "goniometric-overflow.json");
    const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, material({1, 1, 1})},
                                         Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(r) == "");
}
