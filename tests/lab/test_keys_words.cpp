// Keys and words in front of a class: Shift+digit within one frame, the preset keys the help names,
// German for every text, one German term per concept, one decimal convention, and formulas that
// wrap between numbers, never inside one.
#include <imgui.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "app/i18n/i18n.hpp"
#include "app/i18n/labels.hpp"
#include "app/state/preset_keys.hpp"
#include "app/ui/imgui_sfml_adapter.hpp"
#include "app/views/formula.hpp"
#include "app/views/inspection.hpp"
#include "app/views/steps.hpp"
#include "lab_test_scenes.hpp"
#include "lightlab/presets.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {
struct ImGuiContextGuard {
    ImGuiContextGuard() { ImGui::CreateContext(); }
    ~ImGuiContextGuard() { ImGui::DestroyContext(); }
};

sf::Event key(bool down, sf::Keyboard::Key code, bool shift) {
    sf::Event e;
    e.type = down ? sf::Event::KeyPressed : sf::Event::KeyReleased;
    e.key.code = code;
    e.key.alt = e.key.control = e.key.system = false;
    e.key.shift = shift;
    return e;
}

/// The digit and Shift of a key name as the help writes it ("7", "Shift+3", "Umschalt+3").
std::pair<int, bool> parseKey(const std::string& name) {
    const auto plus = name.find('+');
    const std::string digit = plus == std::string::npos ? name : name.substr(plus + 1);
    REQUIRE(digit.size() == 1);
    return {digit[0] - '0', plus != std::string::npos};
}
}  // namespace

TEST_CASE("Shift down, 3 down, 3 up, Shift up within one frame is Shift+3, which opens preset 13",
          "[lab][adapter][keys]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    using K = sf::Keyboard;
    adapter.handleEvent(key(true, K::LShift, true));
    adapter.handleEvent(key(true, K::Num3, true));
    adapter.handleEvent(key(false, K::Num3, true));
    adapter.handleEvent(key(false, K::LShift, false));  // SFML reports Shift up on its own release
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.KeysDown[K::Num3]);
    CHECK(io.KeyShift);
    CHECK(presetIndexForKey(3, io.KeyShift) == 12);  // the thirteenth preset, 0-based
    // The next frame: nothing pressed, Shift up.
    adapter.newFrame({800, 600}, 0.016f);
    CHECK_FALSE(io.KeysDown[K::Num3]);
    CHECK_FALSE(io.KeyShift);
}

TEST_CASE("Shift released before the digit within one frame leaves the digit plain", "[lab][adapter][keys]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    using K = sf::Keyboard;
    adapter.handleEvent(key(true, K::LShift, true));
    adapter.handleEvent(key(false, K::LShift, false));
    adapter.handleEvent(key(true, K::Num3, false));
    adapter.handleEvent(key(false, K::Num3, false));
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.KeysDown[K::Num3]);
    CHECK_FALSE(io.KeyShift);
    CHECK(presetIndexForKey(3, io.KeyShift) == 2);  // the third preset
}

TEST_CASE("a Shift held across frames is seen in every frame until released", "[lab][adapter][keys]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    adapter.handleEvent(key(true, sf::Keyboard::RShift, true));
    adapter.newFrame({800, 600}, 0.016f);
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.KeyShift);
    adapter.handleEvent(key(false, sf::Keyboard::RShift, false));
    adapter.newFrame({800, 600}, 0.016f);
    CHECK_FALSE(io.KeyShift);
}

TEST_CASE("preset keys: 1 … 9, 0 open presets 1 to 10, Shift+1 … Shift+9 presets 11 to 19", "[lab][keys]") {
    CHECK(presetIndexForKey(1, false) == 0);
    CHECK(presetIndexForKey(9, false) == 8);
    CHECK(presetIndexForKey(0, false) == 9);
    CHECK(presetIndexForKey(1, true) == 10);
    CHECK(presetIndexForKey(5, true) == 14);
    CHECK(presetIndexForKey(9, true) == 18);
    CHECK(presetIndexForKey(0, true) == -1);
    CHECK(presetIndexForKey(10, false) == -1);
    const Translator en(Lang::En), de(Lang::De);
    CHECK(presetKeyName(0, en) == "1");
    CHECK(presetKeyName(9, en) == "0");
    CHECK(presetKeyName(12, en) == "Shift+3");
    CHECK(presetKeyName(12, de) == "Umschalt+3");
    CHECK(presetKeyName(19, en).empty());
}

TEST_CASE("the help names the key of every preset and each named key opens that preset", "[lab][keys]") {
    const int count = int(listPresets().size());
    int files = 0;  // every scene file of scenes/ is a preset
    for (const auto& e : std::filesystem::directory_iterator(LIGHTLAB_SOURCE_DIR "/scenes"))
        files += e.path().extension() == ".json";
    CHECK(count == files);
    CHECK(count >= 15);
    const int keyed = std::min(count, kPresetKeyCount);  // the rest: the Presets menu and PageDown / PageUp
    for (Lang lang : {Lang::En, Lang::De}) {
        const Translator tr(lang);
        const std::string help = format(tr("help.keys"), {presetKeysHelp(count, tr)});
        INFO(help);
        // The keys the help lists, in order: every comma- or space-separated key token.
        std::vector<std::string> listed;
        const std::regex token(lang == Lang::En ? "(Shift\\+)?[0-9](?=[,:])" : "(Umschalt\\+)?[0-9](?=[,:])");
        const std::string keysPart = help.substr(0, help.find('\n'));
        for (auto it = std::sregex_iterator(keysPart.begin(), keysPart.end(), token); it != std::sregex_iterator();
             ++it)
            listed.push_back(it->str());
        REQUIRE(int(listed.size()) == keyed);
        std::set<int> opened;
        for (int i = 0; i < keyed; ++i) {
            const auto [digit, shift] = parseKey(listed[std::size_t(i)]);
            CHECK(presetIndexForKey(digit, shift) == i);
            opened.insert(presetIndexForKey(digit, shift));
        }
        CHECK(int(opened.size()) == keyed);
        const std::string last = std::to_string(keyed);
        CHECK(help.find(lang == Lang::En ? "presets 11 to " + last : "Presets 11 bis " + last) != std::string::npos);
        if (count > kPresetKeyCount) {
            // The presets without a key are named with the way to them.
            const std::string rest =
                std::to_string(kPresetKeyCount + 1) + (lang == Lang::En ? " to " : " bis ") + std::to_string(count);
            CHECK(keysPart.find(rest) != std::string::npos);
            CHECK(keysPart.find(lang == Lang::En ? "Presets menu" : "Menü Presets") != std::string::npos);
        }
    }
}

TEST_CASE("Esc says that it leaves presentation mode, in both languages", "[lab][keys][i18n]") {
    const Translator en(Lang::En), de(Lang::De);
    CHECK(std::string(en("presentation.keys")).find("Esc: leave presentation mode") != std::string::npos);
    CHECK(std::string(de("presentation.keys")).find("Esc: Präsentationsmodus beenden") != std::string::npos);
}

TEST_CASE("every text has a German wording of its own unless it is a symbol, a name or the same word", "[lab][i18n]") {
    // Texts that are the same in German: formulas and symbols, names (of models, of the Catmull-Rom
    // spline), and words German uses as they are (Preset, Pin, Term, ambient, bilinear).
    const std::set<std::string> same = {"menu.presets",
                                        "tab.pins",
                                        "inspector.pinned",
                                        "values.n_dot_e",
                                        "values.ambient",
                                        "values.r",
                                        "values.h",
                                        "values.n_dot_l_clamped",
                                        "values.phi",
                                        "values.theta",
                                        "values.theta_blinn",
                                        "values.delivered",
                                        "tip.diffuse",
                                        "tip.specular",
                                        "term.ambient",
                                        "term.ambient_formula",
                                        "term.diffuse_formula",
                                        "term.specular_formula",
                                        "compare.a",
                                        "compare.b",
                                        "cross.lobe_phong",
                                        "cross.lobe_blinn_phong",
                                        "editor.ambient",
                                        "model.lambert",
                                        "model.phong",
                                        "model.blinn_phong",
                                        "student.legend_nan",
                                        "student.term",
                                        "student.q.ambient",
                                        "photometry.unit_cd",
                                        "photometry.bilinear",
                                        "photometry.catmull_rom"};
    std::set<std::string> equal;
    for (const auto& e : translationTable()) {
        INFO(e.key << ": " << e.en);
        if (std::string(e.en) == e.de) {
            equal.insert(e.key);
            CHECK(same.count(e.key) == 1);
        }
    }
    // The list names only texts that are still the same (a text translated since leaves it).
    CHECK(equal == same);
}

TEST_CASE("German uses one term per concept", "[lab][i18n]") {
    // The lecture's words (i18n_strings.cpp, first lines); a synonym on the left would be a second term.
    const std::vector<std::pair<std::regex, std::string>> synonyms = {
        {std::regex("Verteilungskörper"), "Lichtstärkekörper"},
        {std::regex("Flächenlicht(?!quelle)"), "Flächenlichtquelle"},
        {std::regex("Punktlicht(?!quelle)"), "Punktlichtquelle"},
        {std::regex("Richtungslicht(?!quelle)"), "Richtungslichtquelle"},
    };
    for (const auto& e : translationTable())
        for (const auto& [synonym, term] : synonyms) {
            INFO(e.key << ": " << e.de << " (the term is " << term << ")");
            CHECK_FALSE(std::regex_search(std::string(e.de), synonym));
        }
}

TEST_CASE("numbers keep the decimal point in both languages", "[lab][i18n]") {
    // A decimal comma between digits ("0,5") would be the second convention; lists write ", ".
    const std::regex decimalComma("[0-9],[0-9]");
    for (const auto& e : translationTable()) {
        INFO(e.key << ": " << e.de);
        CHECK_FALSE(std::regex_search(std::string(e.de), decimalComma));
        CHECK_FALSE(std::regex_search(std::string(e.en), decimalComma));
    }
    // The numbers a German step writes: n·l = cos 60° = 0.5 at the test point (lab_test_scenes.hpp).
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const Pin pin{32, 32, PixelHit{{0, 0, 1}, {0, 0, 1}, 0}};
    const auto result = inspectPin(scene, pin);
    REQUIRE(result);
    const auto steps = buildSteps(scene, pin, &*result, Translator(Lang::De));
    bool sawHalf = false;
    for (const auto& s : steps) {
        INFO(s.id << ": " << s.sentence);
        CHECK_FALSE(std::regex_search(s.sentence, decimalComma));
        sawHalf |= s.sentence.find("n·l = 0.500") != std::string::npos;
    }
    CHECK(sawHalf);
}

TEST_CASE("the names of estimators, shapes and exercises are German in the German UI", "[lab][i18n]") {
    const Translator de(Lang::De), en(Lang::En);
    CHECK(label(AreaEstimator::ClosedForm, de) == "geschlossene Form");
    CHECK(label(AreaEstimator::Stratified, de) == "geschichtet");
    CHECK(label(AreaShape::Rectangle, de) == "Rechteck");
    CHECK(label(AreaEstimator::Stratified, en) == "stratified");
    CHECK(exerciseTitle("ex08", "Spot factor", de) == "Spot-Faktor");
    CHECK(exerciseTitle("ex99", "Something new", de) == "Something new");  // not in the table: the manifest's
    CHECK(de.missing().empty());
}

TEST_CASE("a formula wraps between numbers: an exponent stays with its base", "[lab][formula]") {
    // Phong at the test point: r·e = 0.5, p = 10; the line of light 1 holds "0.500" then "^10".
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const Pin pin{32, 32, PixelHit{{0, 0, 1}, {0, 0, 1}, 0}};
    const auto result = inspectPin(scene, pin);
    REQUIRE(result);
    const Formula f = buildFormula(scene, scene.objects[0].material, *result, Translator(Lang::En));
    REQUIRE(f.lines.size() >= 3);
    const FormulaLine& line = f.lines[2];
    const auto exponent = std::find_if(line.segments.begin(), line.segments.end(),
                                       [](const FormulaSegment& s) { return s.text == "^10"; });
    REQUIRE(exponent != line.segments.end());
    REQUIRE(exponent != line.segments.begin());
    CHECK(std::prev(exponent)->text == "0.500");
    const std::size_t at = std::size_t(exponent - line.segments.begin());
    // Every segment 10 wide; a width that ends exactly after the base would put the exponent alone
    // on the next line. It goes there with its base instead.
    const std::vector<float> widths(line.segments.size(), 10.0f);
    const float available = 10.0f * float(at);  // room for segments 0 … at-1
    const auto breaks = wrapBefore(line, widths, available, 0);
    REQUIRE_FALSE(breaks.empty());
    CHECK(std::find(breaks.begin(), breaks.end(), at) == breaks.end());
    CHECK(breaks.front() == at - 1);
    // No line anywhere is broken between a number and its exponent, for any width.
    for (float w : {25.0f, 40.0f, 65.0f, 100.0f, 160.0f})
        for (const auto& l : f.lines) {
            const std::vector<float> ws(l.segments.size(), 10.0f);
            for (std::size_t b : wrapBefore(l, ws, w, 5)) CHECK_FALSE(l.segments[b].text.starts_with('^'));
        }
}

TEST_CASE("a step's sentence wraps at spaces only, so no number is broken across lines", "[lab][steps]") {
    // Width = bytes: a line of at most 20. ImGui's wrapping would break after "0." of "0.916^64".
    const auto bytes = [](std::string_view s) { return float(s.size()); };
    const std::string sentence = "max(0, r·e)^p = 0.916^64 = 0.0036, so the highlight is small.\nSecond line.";
    const auto lines = wrapAtSpaces(sentence, 20, bytes);
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        INFO(lines[i]);
        CHECK((bytes(lines[i]) <= 20 || lines[i].find(' ') == std::string::npos));
        CHECK_FALSE(lines[i].starts_with(' '));
        joined += (i == 0 ? "" : " ") + lines[i];
    }
    // The words in order, each whole on one line; the explicit newline ends a line.
    CHECK(joined == "max(0, r·e)^p = 0.916^64 = 0.0036, so the highlight is small. Second line.");
    CHECK(std::any_of(lines.begin(), lines.end(),
                      [](const std::string& l) { return l.find("0.916^64") != std::string::npos; }));
    CHECK(lines.back() == "Second line.");
    CHECK(wrapAtSpaces("", 20, bytes) == std::vector<std::string>{""});
}
