// The overlays' geometry without a window: arrow labels beside their heads, nearly parallel arrows
// kept apart, the side inset's projection, the difference after the display step, the spot falloff.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "app/views/arrow_layout.hpp"
#include "app/views/image_ops.hpp"
#include "app/views/inset_view.hpp"
#include "app/views/light_plots.hpp"
#include "lightlab/scene.hpp"

using namespace lightlab;
using namespace lightlab::lab;

TEST_CASE("arrow layout: labels lie beyond their heads, clear of each other and of the pin's ring", "[lab][views]") {
    // n up, l nearly along n (5° apart on the screen), e end-on (a dot at the origin).
    const glm::vec2 o(200, 200), size(12, 16);
    const float a = 5 * std::numbers::pi_v<float> / 180;
    const std::vector<ScreenArrow> arrows = {
        {o, o + glm::vec2(0, -80), size}, {o, o + 80.0f * glm::vec2(std::sin(a), -std::cos(a)), size}, {o, o, size}};
    const auto placed = layoutArrows(arrows);
    REQUIRE(placed.size() == 3);
    // n keeps its length; l, nearly parallel to it, is drawn 0.72 as long.
    CHECK(glm::length(placed[0].tip - o) == Approx(80));
    CHECK(glm::length(placed[1].tip - o) == Approx(80 * 0.72));
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t k = 0; k < 3; ++k) {
            if (i != k)
                CHECK_FALSE(
                    rectanglesOverlap(placed[i].labelMin, placed[i].labelMax, placed[k].labelMin, placed[k].labelMax));
            // No head inside a label.
            const glm::vec2 t = placed[k].tip;
            if (glm::length(t - o) > 1)
                CHECK_FALSE((t.x > placed[i].labelMin.x && t.x < placed[i].labelMax.x && t.y > placed[i].labelMin.y &&
                             t.y < placed[i].labelMax.y));
        }
        // Outside the ring of radius 12 around the pinned point.
        const glm::vec2 nearest = glm::clamp(o, placed[i].labelMin, placed[i].labelMax);
        CHECK(glm::length(nearest - o) >= 12);
    }
    // n's label right above its head: its lower edge 5 pixels beyond the tip.
    CHECK(placed[0].labelMax.y == Approx(200 - 80 - 5));
}

TEST_CASE("arrow layout: labels keep clear of the other text on the screen and inside the image", "[lab][views]") {
    // One arrow pointing right from (100, 100), 50 long: its 10 × 10 label would sit at x 155..165,
    // y 95..105 (5 px beyond the tip, centred on the arrow's line).
    const glm::vec2 o(100, 100), size(10, 10);
    const std::vector<ScreenArrow> arrows = {{o, o + glm::vec2(50, 0), size}};
    const auto free = layoutArrows(arrows);
    CHECK(free[0].labelMin.x == Approx(155));
    CHECK(free[0].labelMin.y == Approx(95));
    // A light's name lies there: the label moves off it, along the arrow's perpendicular.
    const ScreenBox name{{150, 90}, {190, 108}};
    const auto moved = layoutArrows(arrows, {}, {{name}, false, {}});
    CHECK_FALSE(rectanglesOverlap(moved[0].labelMin, moved[0].labelMax, name.min, name.max));
    CHECK(moved[0].labelMin.x == Approx(155));  // still beyond the tip, only shifted sideways
    // An image whose right edge is at x = 160: the label is moved back inside it, whole.
    const auto inside = layoutArrows(arrows, {}, {{}, true, {{0, 0}, {160, 200}}});
    CHECK(inside[0].labelMax.x == Approx(160));
    CHECK(inside[0].labelMax.x - inside[0].labelMin.x == Approx(10));
}

TEST_CASE("overlay placement: the first candidate inside the bounds that meets nothing", "[lab][views]") {
    const ScreenBox bounds{{0, 0}, {100, 100}};
    const std::vector<ScreenBox> corners = {
        {{60, 0}, {100, 40}}, {{0, 0}, {40, 40}}, {{60, 60}, {100, 100}}, {{90, 90}, {130, 130}}};
    // A pin's box in the top right corner: the top left is the first free one.
    CHECK(firstFreeBox(corners, {{{70, 10}, {80, 20}}}, bounds) == 1);
    // Boxes that only touch do not meet (max is exclusive).
    CHECK(firstFreeBox(corners, {{{40, 0}, {60, 40}}}, bounds) == 0);
    // Everything inside the bounds taken, and the last candidate reaches out of them: none.
    CHECK(firstFreeBox(corners, {{{0, 0}, {100, 100}}}, bounds) == -1);
}

TEST_CASE("inset view: 90° aside, the camera's backward axis has its full length", "[lab][views]") {
    Camera camera;
    camera.position = {0, 0, 5};
    camera.target = {0, 0, 0};
    camera.up = {0, 1, 0};
    const InsetView side = insetView(camera, 90, 0);
    const glm::dvec2 e = projectInset(side, {0, 0, 1});
    CHECK(std::hypot(e.x, e.y) == Approx(1));
    CHECK(glm::dot(side.forward, Vec3(0, 0, -1)) == Approx(0).margin(1e-12));
    const InsetView front = insetView(camera, 0, 0);
    const glm::dvec2 eFront = projectInset(front, {0, 0, 1});
    CHECK(std::hypot(eFront.x, eFront.y) == Approx(0).margin(1e-12));
    // Pitch 30° looks from above: the up direction appears shortened to cos 30°.
    const glm::dvec2 up = projectInset(insetView(camera, 0, 30), {0, 1, 0});
    CHECK(up.y == Approx(std::cos(std::numbers::pi / 6)));
}

TEST_CASE("difference image: after the display step clamp and preserve-hue differ, before it they do not",
          "[lab][views]") {
    // (2, 1, 0.5): clamp gives (1, 1, 0.5), preserve-hue (1, 0.5, 0.25): |A − B| = (0, 0.5, 0.25).
    const std::vector<Color> img = {Color(2, 1, 0.5)};
    const DifferenceImage linear = differenceImage(img, img, 1);
    CHECK(linear.maxDifference == 0);
    const DifferenceImage shown = displayedDifferenceImage(img, DisplayMode::Clamp, img, DisplayMode::PreserveHue, 2);
    CHECK(shown.maxDifference == Approx(0.5));
    CHECK(shown.meanDifference == Approx(0.75 / 3));
    CHECK(int(shown.rgba[0]) == 0);
    CHECK(int(shown.rgba[1]) == 255);  // 2 · 0.5 = 1
    CHECK(int(shown.rgba[2]) == 128);  // round(255 · 0.5)

    Scene a;
    Scene b = a;
    b.display = DisplayMode::PreserveHue;
    CHECK(differOnlyInDisplay(a, b));
    b.ambient = Color(0.3, 0.3, 0.3);
    CHECK_FALSE(differOnlyInDisplay(a, b));
    CHECK_FALSE(differOnlyInDisplay(a, a));
}

TEST_CASE("spot falloff: cos^n α inside the cone, 0 beyond the cutoff", "[lab][views]") {
    Scene scene;
    SpotLight spot;
    spot.position = {0, 3, 0};
    spot.axis = {0, -1, 0};
    spot.cutoffDeg = 30;
    spot.exponent = 4;
    Light light;
    light.source = spot;
    scene.lights.push_back(light);
    const SpotFalloff f = spotFalloff(scene, 0, nullptr, 40);
    REQUIRE(f.samples.size() == 40);
    CHECK(f.alphaMaxDeg == Approx(40));
    for (const auto& s : f.samples) {
        if (std::abs(s.alphaDeg - 30) < 1e-9) continue;
        const double expected = s.alphaDeg < 30 ? std::pow(std::cos(s.alphaDeg * std::numbers::pi / 180), 4) : 0;
        CHECK(s.factor == Approx(expected).margin(1e-12));
    }
    CHECK_FALSE(f.pinAlphaDeg);
    CHECK(spotFalloff(scene, 1, nullptr, 40).light == -1);
}
