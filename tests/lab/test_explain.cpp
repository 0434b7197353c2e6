// The step-through, the formula with numbers and the inspector's value rows, on a point whose
// numbers are worked out by hand: n = e = (0, 0, 1), l at 60° (n·l = 0.5), r_d = 0.8, r_s = 0.5,
// p = q = 10, I = 1, I_a = 0.1.
#include <catch2/catch.hpp>

#include <algorithm>

#include "app/state/scene_session.hpp"
#include "app/ui/value_rows.hpp"
#include "app/views/formula.hpp"
#include "app/views/inspection.hpp"
#include "app/views/steps.hpp"
#include "lab_test_scenes.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {
Pin frontPoint() { return Pin{32, 32, PixelHit{{0, 0, 1}, {0, 0, 1}, 0}}; }

std::vector<std::string> ids(const std::vector<Step>& steps) {
    std::vector<std::string> out;
    for (const auto& s : steps) out.push_back(s.id);
    return out;
}
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
const Step& stepWithId(const std::vector<Step>& steps, const std::string& id) {
    return *std::find_if(steps.begin(), steps.end(), [&](const Step& s) { return s.id == id; });
}
}  // namespace

TEST_CASE("Phong: the steps follow the lecture's order and carry the pixel's numbers", "[lab][steps]") {
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const Translator tr(Lang::En);
    const auto result = inspectPin(scene, frontPoint());
    REQUIRE(result);
    const auto steps = buildSteps(scene, frontPoint(), &*result, tr);
    CHECK(ids(steps) == std::vector<std::string>{"hit", "eye", "ambient", "light", "attenuation", "spot", "n_dot_l",
                                                 "diffuse", "reflect", "specular_power", "specular", "sum", "display"});
    CHECK(stepWithId(steps, "hit").vector == VectorTag::N);
    CHECK(stepWithId(steps, "eye").vector == VectorTag::E);
    CHECK(stepWithId(steps, "reflect").vector == VectorTag::R);
    CHECK(stepWithId(steps, "light").light == 0);
    // cos φ = 0.5, φ = 60°; diffuse = 1 · 0.8 · 0.5 = 0.4; r·e = 0.5, 0.5^10 = 0.000977; specular = 0.5 · that.
    CHECK(contains(stepWithId(steps, "n_dot_l").sentence, "n·l = 0.500"));
    CHECK(contains(stepWithId(steps, "n_dot_l").sentence, "60.0°"));
    CHECK(contains(stepWithId(steps, "diffuse").sentence, "= (0.400, 0.400, 0.400)"));
    CHECK(contains(stepWithId(steps, "reflect").sentence, "(-0.866, 0, 0.500)"));
    CHECK(contains(stepWithId(steps, "specular_power").sentence, "0.500^10 = 0.000977"));
    CHECK(contains(stepWithId(steps, "ambient").sentence, "= (0.080, 0.080, 0.080)"));
    CHECK(contains(stepWithId(steps, "sum").sentence, "= (0.480, 0.480, 0.480)"));
    CHECK(contains(stepWithId(steps, "display").sentence, "8-bit (123, 123, 123)"));  // round(255 · 0.4805)
}

TEST_CASE("Blinn-Phong uses h and Lambert has no specular steps", "[lab][steps]") {
    const Translator tr(Lang::En);
    {
        const Scene scene = lab_tests::sphereWithSun(LightingModel::BlinnPhong);
        const auto r = inspectPin(scene, frontPoint());
        const auto steps = buildSteps(scene, frontPoint(), &*r, tr);
        CHECK(stepWithId(steps, "half").vector == VectorTag::H);
        // h bisects l (60°) and e (0°): n·h = cos 30° = 0.866.
        CHECK(contains(stepWithId(steps, "specular_power").sentence, "n·h = 0.866"));
        CHECK(std::none_of(steps.begin(), steps.end(), [](const Step& s) { return s.id == "reflect"; }));
    }
    {
        const Scene scene = lab_tests::sphereWithSun(LightingModel::Lambert);
        const auto r = inspectPin(scene, frontPoint());
        const auto steps = buildSteps(scene, frontPoint(), &*r, tr);
        CHECK(ids(steps) == std::vector<std::string>{"hit", "eye", "ambient", "light", "attenuation", "spot", "n_dot_l",
                                                     "diffuse", "specular", "sum", "display"});
        CHECK(contains(stepWithId(steps, "specular").sentence, "Lambert"));
    }
}

TEST_CASE("a light behind the surface stops at n·l and says why in both languages", "[lab][steps]") {
    Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    std::get<DirectionalLight>(scene.lights[0].source).direction = {0, 0, -1};
    const auto r = inspectPin(scene, frontPoint());
    const auto en = buildSteps(scene, frontPoint(), &*r, Translator(Lang::En));
    CHECK(ids(en) == std::vector<std::string>{"hit", "eye", "ambient", "light", "attenuation", "spot", "n_dot_l", "sum",
                                              "display"});
    CHECK(contains(stepWithId(en, "n_dot_l").sentence, "behind the surface"));
    const auto de = buildSteps(scene, frontPoint(), &*r, Translator(Lang::De));
    CHECK(contains(stepWithId(de, "n_dot_l").sentence, "hinter der Fläche"));
}

TEST_CASE("a spot that does not reach the point says so at the spot step", "[lab][steps]") {
    Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    Light spot;
    spot.name = "spot";
    spot.source = SpotLight{{0, 0, 5}, {0, 1, 0}, 20, 4, {1, 1, 1}, {}};  // shines upward, away from the ball
    scene.lights = {spot};
    const auto r = inspectPin(scene, frontPoint());
    const auto steps = buildSteps(scene, frontPoint(), &*r, Translator(Lang::En));
    CHECK(ids(steps) ==
          std::vector<std::string>{"hit", "eye", "ambient", "light", "attenuation", "spot", "sum", "display"});
    CHECK(contains(stepWithId(steps, "spot").sentence, "outside the cone"));
}

TEST_CASE("the formula puts the pixel's numbers in and tags them so a step can highlight its term", "[lab][formula]") {
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const auto r = inspectPin(scene, frontPoint());
    const Formula f = buildFormula(scene, scene.objects[0].material, *r, Translator(Lang::En));
    REQUIRE(f.lines.size() == 4);  // symbolic, ambient, one light, total
    CHECK(contains(f.lines[0].text(), "max(0, r_j·e)^p"));
    CHECK(contains(f.lines[2].text(), "(0.800, 0.800, 0.800)·0.500"));
    CHECK(contains(f.lines[2].text(), "·0.500^10"));
    CHECK(contains(f.lines[3].text(), "= (0.480, 0.480, 0.480)"));
    const auto steps = buildSteps(scene, frontPoint(), &*r, Translator(Lang::En));
    const Step& ndotl = stepWithId(steps, "n_dot_l");
    std::vector<std::string> lit;
    for (const auto& line : f.lines)
        for (const auto& seg : line.segments)
            if (isHighlighted(seg, ndotl)) lit.push_back(seg.text);
    CHECK(lit == std::vector<std::string>{"max(0, n·l_j)", "0.500"});
    CHECK(contains(symbolicFormula(LightingModel::BlinnPhong).text(), "max(0, n·h_j)^q"));
    CHECK_FALSE(contains(symbolicFormula(LightingModel::Lambert).text(), "r_s"));
}

TEST_CASE("the value rows use `lightlab shade`'s keys and hold core's numbers and the angles", "[lab][values]") {
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const auto r = inspectPin(scene, frontPoint());
    const auto rows = valueRows(scene, frontPoint(), *r, Translator(Lang::En));
    auto value = [&](const std::string& key) -> const ValueRow& {
        auto it = std::find_if(rows.begin(), rows.end(), [&](const ValueRow& row) { return row.key == key; });
        REQUIRE(it != rows.end());
        return *it;
    };
    CHECK(value("lights[0].n_dot_l").values[0] == Approx(0.5));
    CHECK(value("lights[0].phi_deg").values[0] == Approx(60));
    CHECK(value("lights[0].theta_deg").values[0] == Approx(60));  // Θ between r and e
    CHECK(value("lights[0].specular_factor").values[0] == Approx(std::pow(0.5, 10)));
    CHECK(value("lights[0].diffuse").values[1] == Approx(0.4));
    CHECK(value("total").values[0] == Approx(0.08 + 0.4 + 0.5 * std::pow(0.5, 10)));
    CHECK(value("e").vector == VectorTag::E);
    CHECK(value("lights[0].skipped_diffuse").text == "—");
}

TEST_CASE("a goniometric light's step is the table look-up, not a spot factor", "[lab][steps]") {
    LabState state;
    REQUIRE(openSceneFile(state, std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/07-goniometric.json", "goniometric"));
    REQUIRE(pinPixel(state, 320, 300, false));  // on the floor, lit by the table (as the xvfb test)
    const Pin& pin = *state.selected();
    REQUIRE(pin.hit.hit());
    const auto r = inspectPin(state.scene, pin);
    REQUIRE(r);
    for (Lang lang : {Lang::En, Lang::De}) {
        const Translator tr(lang);
        const auto steps = buildSteps(state.scene, pin, &*r, tr);
        const auto ids_ = ids(steps);
        CHECK(std::count(ids_.begin(), ids_.end(), "table") == 1);
        CHECK(std::count(ids_.begin(), ids_.end(), "spot") == 0);
        const std::string title = tr("step.title.table");
        CHECK(title == (lang == Lang::En ? "Table look-up I(θ, φ)" : "Tabellenwert I(θ, φ)"));
        CHECK(contains(stepWithId(steps, "table").sentence, lang == Lang::En ? "Table value" : "Tabellenwert"));
        CHECK(tr.missing().empty());
    }
}
