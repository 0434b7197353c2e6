// The lab in front of a class (docs/lab.md#layout-and-legibility): at the common projector and laptop sizes, in
// both layouts and both languages, every preset's text is whole, apart from other text, and off the
// pinned pixel and the lights' handles -- measured by the lab itself (the state dump's
// "legibility"). Also the preset card, and what the lab does without an X display.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lab_process.hpp"

using namespace lab_process;
using nlohmann::json;

namespace {
struct Preset {
    std::string stem;
    int width = 0, height = 0;
};

std::vector<Preset> presets() {
    std::vector<Preset> all;
    for (const auto& e : std::filesystem::directory_iterator(LIGHTLAB_SOURCE_DIR "/scenes")) {
        if (e.path().extension() != ".json") continue;
        const json scene = readJson(e.path().string());
        all.push_back(
            {e.path().stem().string(), scene["image"]["width"].get<int>(), scene["image"]["height"].get<int>()});
    }
    std::sort(all.begin(), all.end(), [](const Preset& a, const Preset& b) { return a.stem < b.stem; });
    return all;
}

std::string line(const json& j) { return j.dump() + "\n"; }

/// Every fault of one dump, one per line, for the failure message.
std::string faults(const json& legibility) {
    std::string out;
    for (const auto& c : legibility["clipped"]) out += "  clipped: " + c.dump() + "\n";
    for (const auto& c : legibility["cut_off_windows"]) out += "  cut off: " + c.dump() + "\n";
    for (const auto& o : legibility["overlapping"]) out += "  overlapping: " + o.dump() + "\n";
    for (const auto& c : legibility["covered_marks"]) out += "  covering a mark: " + c.dump() + "\n";
    return out;
}

/// Runs the lab at `size` (WxH) with `script`, then reads each combination's dump ("label\tdump path").
std::vector<std::pair<std::string, json>> runAndRead(const std::string& size, const std::string& scriptName,
                                                     const std::string& script,
                                                     const std::vector<std::string>& combos) {
    const std::string scriptFile = tempPath(scriptName);
    writeText(scriptFile, script);
    REQUIRE(runLabOnScreen(size + "x24", "--window " + size + " --script " + quote(scriptFile)) == 0);
    std::vector<std::pair<std::string, json>> read;
    for (const std::string& c : combos)
        read.emplace_back(c.substr(0, c.find('\t')), readJson(c.substr(c.find('\t') + 1)));
    return read;
}

/// No text clipped, cut off, over other text or over a mark, in one dump's legibility.
void checkNoFaults(const json& l) {
    CHECK(l["marks"].get<int>() >= 1);
    CHECK(l["clipped"].empty());
    CHECK(l["cut_off_windows"].empty());
    CHECK(l["overlapping"].empty());
    CHECK(l["covered_marks"].empty());
}

std::string withoutSpaces(const std::string& s) {
    std::string out;
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c))) out += c;
    return out;
}

/// One lab at w × h steps through both languages, both layouts and every preset with a pin, and
/// every dump must report no fault.
void checkEveryPresetAt(int w, int h) {
    const auto all = presets();
    REQUIRE(all.size() >= 15);
    const std::string tag = std::to_string(w) + "x" + std::to_string(h);
    std::string script;
    std::vector<std::string> combos;
    for (const char* lang : {"en", "de"})
        for (const bool presentation : {false, true})
            for (const Preset& p : all) {
                const std::string combo = tag + " " + lang + (presentation ? " presentation " : " normal ") + p.stem;
                const std::string dump = tempPath("legibility_" + std::to_string(combos.size()) + "_" + tag + ".json");
                script += line({{"action", "set_preset"}, {"name", p.stem}});
                script += line({{"action", "set_lang"}, {"lang", lang}});
                script += line({{"action", "presentation"}, {"on", presentation}});
                script += line({{"action", "main_view"}, {"view", "3d"}});
                // A pin low in the middle of the picture: the floor or the object (area-light's floor).
                script += line({{"action", "pin"}, {"x", p.width / 2}, {"y", p.height * 3 / 4}});
                script += line({{"action", "wait_frames"}, {"n", 3}});
                script += line({{"action", "dump_state"}, {"file", dump}});
                combos.push_back(combo + "\t" + dump);
            }
    script += line({{"action", "quit"}});
    for (const auto& [combo, st] : runAndRead(tag, "legibility_" + tag + ".jsonl", script, combos)) {
        const json& l = st["legibility"];
        INFO(combo << "\n" << faults(l));
        // The measure saw the frame's text and the pin (else it could not fail): in presentation mode
        // with the pin on the background (the spectral presets' chips leave it there) the card's
        // number, title and description, the key hints and the formula are at least five items.
        CHECK(l["text_items"].get<int>() >= 5);
        checkNoFaults(l);
    }
}
}  // namespace

// The sweep, one test per window size (tests/lab/CMakeLists.txt runs each as its own ctest test).
TEST_CASE("legibility sweep at 1024x768", "[.][lab][xvfb][legibility]") { checkEveryPresetAt(1024, 768); }
TEST_CASE("legibility sweep at 1280x720", "[.][lab][xvfb][legibility]") { checkEveryPresetAt(1280, 720); }
TEST_CASE("legibility sweep at 1600x900", "[.][lab][xvfb][legibility]") { checkEveryPresetAt(1600, 900); }
TEST_CASE("legibility sweep at 1920x1080", "[.][lab][xvfb][legibility]") { checkEveryPresetAt(1920, 1080); }

namespace {
/// A pixel worth inspecting: where the sweep's one pin per preset does not go.
struct Inspection {
    std::string preset;
    int x = 0, y = 0;
    bool spectral = false;
};

/// The drawn numbers of one text that break the views' convention (docs/lab.md#numbers-on-screen):
/// values with 3 decimals, angles (followed by °) with 1; a model's parameter as in the scene file
/// (after "p = ", "q = ", "n = " or "^") and a lone value too small for 3 decimals (written in 3
/// significant digits: 1.25e-05, 0.000755) are left to the parameter and small-value rules, and a
/// plot's tick (a text that is one number with at most one decimal: "0.6") to the plot; digits in a
/// word with a slash (a file's path) are no number.
std::vector<std::string> numbersOffConvention(const std::string& text) {
    std::vector<std::string> off;
    const bool tick = !text.empty() && text.size() <= 5 && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
    }) && (text.find('.') == std::string::npos || text.find('.') + 2 == text.size());
    if (tick) return off;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(text[i])) ||
            (i > 0 && (std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.')))
            continue;
        std::size_t end = i;
        while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
        if (end >= text.size() || text[end] != '.' || end + 1 >= text.size() ||
            !std::isdigit(static_cast<unsigned char>(text[end + 1]))) {
            i = end;
            continue;
        }
        std::size_t fracEnd = end + 1;
        while (fracEnd < text.size() && std::isdigit(static_cast<unsigned char>(text[fracEnd]))) ++fracEnd;
        // Digits within a word that holds a slash are a file's path or a fraction, not a value.
        const std::size_t wordStart =
            text.find_last_of(' ', i) == std::string::npos ? 0 : text.find_last_of(' ', i) + 1;
        const std::size_t wordEnd = std::min(text.find(' ', fracEnd), text.size());
        if (text.substr(wordStart, wordEnd - wordStart).find('/') != std::string::npos) {
            i = fracEnd;
            continue;
        }
        const std::string number = text.substr(i, fracEnd - i);
        const std::size_t decimals = fracEnd - end - 1;
        const bool angle = text.compare(fracEnd, 2, "°") == 0;
        const std::string before = text.substr(i >= 4 ? i - 4 : 0, i >= 4 ? 4 : i);
        const bool parameter = (before.size() >= 1 && before.back() == '^') ||
                               (before.size() >= 4 && (before == "p = " || before == "q = " || before == "n = "));
        const bool small = number.rfind("0.00", 0) == 0 || text.compare(fracEnd, 1, "e") == 0;
        const bool ok = angle ? decimals == 1 : (decimals == 3 || parameter || small);
        if (!ok) off.push_back(number + (angle ? "°" : "") + " in \"" + text + "\"");
        i = fracEnd;
    }
    return off;
}

/// The windows whose numbers follow the convention: the inspector (formula, steps, values, pins),
/// the cross-section and the bottom panel's tabs but the Spectrum tab (which writes colorimetry
/// as CIE's tables do, XYZ and x, y with 4 decimals and Ra with 1: docs/spectral.md).
bool convenedWindow(const std::string& window) {
    return window.rfind("Inspector", 0) == 0 || window.rfind("Inspektor", 0) == 0 ||
           window.find("###cross") != std::string::npos || window.find("###bottom") != std::string::npos;
}
}  // namespace

TEST_CASE("legibility at 1024x768: every tab on pins where vectors crowd, and every view writes numbers one way",
          "[lab][xvfb][legibility]") {
    // l, e and n nearly together (a chip of the metamerism preset, seen from above with the lamp
    // above it), the floor of local-vs-global below its lamp, and one pin per light type.
    const std::vector<Inspection> pins = {
        {"metamerism", 150, 200, true}, {"metamerism", 360, 200, true}, {"local-vs-global", 320, 440},
        {"phong-table", 240, 170},      {"spot-light", 320, 330},       {"goniometric", 320, 330},
        {"area-light", 320, 380},       {"superposition", 256, 300},    {"colour-rendering", 256, 256, true}};
    const std::vector<std::pair<std::string, std::string>> tabs = {
        {"steps", "terms"}, {"values", "table"}, {"pins", "compare"}, {"editor", "light"}, {"steps", "spectrum"}};
    std::string script;
    std::vector<std::string> combos;
    for (const char* lang : {"en", "de"})
        for (const Inspection& i : pins) {
            script += line({{"action", "set_preset"}, {"name", i.preset}});
            script += line({{"action", "set_lang"}, {"lang", lang}});
            script += line({{"action", "main_view"}, {"view", "3d"}});
            script += line({{"action", "pin"}, {"x", i.x}, {"y", i.y}});
            for (const auto& [side, bottom] : tabs) {
                if (bottom == "spectrum" && !i.spectral) continue;
                const std::string dump = tempPath("legibility_tabs_" + std::to_string(combos.size()) + ".json");
                script += line({{"action", "tab"}, {"name", side}});
                script += line({{"action", "tab"}, {"name", bottom}});
                script += line({{"action", "wait_frames"}, {"n", 2}});
                script += line({{"action", "dump_state"}, {"file", dump}});
                combos.push_back(std::string(lang) + " " + i.preset + " pin (" + std::to_string(i.x) + ", " +
                                 std::to_string(i.y) + ") tabs " + side + " + " + bottom + "\t" + dump);
            }
        }
    script += line({{"action", "quit"}});
    int numbersSeen = 0;
    for (const auto& [combo, st] : runAndRead("1024x768", "legibility_tabs.jsonl", script, combos)) {
        const json& l = st["legibility"];
        INFO(combo << "\n" << faults(l));
        checkNoFaults(l);
        std::string off;
        const bool spectrumTab = combo.find("+ spectrum") != std::string::npos;
        for (const auto& t : l["texts"]) {
            const std::string window = t["window"];
            if (!convenedWindow(window) || (spectrumTab && window.find("###bottom") != std::string::npos)) continue;
            const std::string text = t["text"];
            for (const std::string& o : numbersOffConvention(text)) off += "  " + o + "\n";
            numbersSeen += int(std::count(text.begin(), text.end(), '.'));
        }
        INFO("numbers off the convention:\n" << off);
        CHECK(off.empty());
    }
    CHECK(numbersSeen > 1000);  // the check read the views' numbers (else it could not fail)
}

TEST_CASE("the numbers convention: 3 decimals for values, 1 for angles, parameters as written", "[lab][legibility]") {
    CHECK(numbersOffConvention("n·l = 0.500, φ = 60.0°").empty());
    CHECK(numbersOffConvention("0.810^20 = 0.015, p = 0.25, x^1.5").empty());
    CHECK(numbersOffConvention("largest 3.58e-06, 0.000755").empty());
    CHECK(numbersOffConvention("Θ = 35.939°").size() == 1);
    CHECK(numbersOffConvention("(0.226, 0.16, 0.960)").size() == 1);
    CHECK(numbersOffConvention("r·e = 0.81").size() == 1);
    CHECK(numbersOffConvention("0.6").empty());    // a plot's tick
    CHECK(numbersOffConvention("0.600").empty());  // a lone value
    CHECK(numbersOffConvention("0.62").size() == 1);
    CHECK(numbersOffConvention("/home/ci12.7A5e/scenes/01-point.json").empty());  // a path
    CHECK(numbersOffConvention("file /srv/v1.2/a.ies, peak 0.61").size() == 1);
}

TEST_CASE("legibility: a window too small for the panels is reported with its clipped text",
          "[lab][xvfb][legibility]") {
    const std::string dump = tempPath("legibility_small.json");
    writeText(tempPath("legibility_small.jsonl"), line({{"action", "wait_frames"}, {"n", 3}}) +
                                                      line({{"action", "dump_state"}, {"file", dump}}) +
                                                      line({{"action", "quit"}}));
    REQUIRE(runLab("--preset area-light --window 480x360 --script " + quote(tempPath("legibility_small.jsonl"))) == 0);
    const json l = readJson(dump)["legibility"];
    // 480 px leave the inspector about 200 px: its value rows cannot fit.
    CHECK(l["clipped"].size() >= 3);
    bool inspector = false;
    for (const auto& c : l["clipped"]) {
        const auto rect = c["rect"], clip = c["clip"];
        // What is reported reaches past its clip rectangle (x + width beyond the clip's).
        if (rect[0].get<double>() + rect[2].get<double>() > clip[0].get<double>() + clip[2].get<double>() + 0.5)
            inspector = true;
    }
    CHECK(inspector);
}

TEST_CASE("legibility: the preset card shows what to look at above the 3D view, in both layouts and languages",
          "[lab][xvfb][legibility]") {
    std::string script;
    std::vector<std::string> dumps;
    for (const char* lang : {"en", "de"})
        for (const bool presentation : {false, true}) {
            dumps.push_back(tempPath(std::string("card_") + lang + (presentation ? "_p" : "_n") + ".json"));
            script += line({{"action", "set_lang"}, {"lang", lang}}) +
                      line({{"action", "presentation"}, {"on", presentation}}) +
                      line({{"action", "wait_frames"}, {"n", 2}}) +
                      line({{"action", "dump_state"}, {"file", dumps.back()}});
        }
    writeText(tempPath("card.jsonl"), script + line({{"action", "quit"}}));
    REQUIRE(runLab("--preset phong-vs-blinn-phong --window 1024x768 --script " + quote(tempPath("card.jsonl"))) == 0);
    const json scene = readJson(LIGHTLAB_SOURCE_DIR "/scenes/05-phong-vs-blinn-phong.json");
    for (std::size_t i = 0; i < dumps.size(); ++i) {
        const json st = readJson(dumps[i]);
        const std::string lang = st["lang"];
        const bool presentation = st["presentation"];
        INFO(lang << (presentation ? " presentation" : " normal"));
        // The scene file's description (not the dump's copy of it) is what must be drawn.
        const std::string description = scene["description"][lang];
        REQUIRE(!description.empty());
        const double viewTop = st["view"]["image_rect"][1];
        std::string drawn;  // the big area's text above the 3D picture, line after line
        float lowest = 0;
        for (const auto& t : st["legibility"]["texts"]) {
            if (t["window"] != "##main") continue;
            const double bottom = t["rect"][1].get<double>() + t["rect"][3].get<double>();
            if (bottom > viewTop) continue;
            drawn += t["text"].get<std::string>();
            lowest = std::max(lowest, float(bottom));
        }
        CHECK(withoutSpaces(drawn).find(withoutSpaces(description)) != std::string::npos);
        CHECK(lowest > 0);
        if (presentation) {  // the title is there too, above the picture
            const std::string title = scene["title"][lang];
            CHECK(withoutSpaces(drawn).find(withoutSpaces(title)) != std::string::npos);
        }
    }
}

TEST_CASE("no X display: the lab says so on stderr and exits with 1 instead of aborting", "[lab][xvfb]") {
    const std::string err = tempPath("no_display_stderr.txt");
    for (const std::string env : {"DISPLAY=:4711", "-u DISPLAY"}) {
        INFO(env);
        const int rc = run("env " + env + " LIGHTLAB_SCENES=" + quote(LIGHTLAB_SOURCE_DIR "/scenes") + " " +
                           quote(LIGHTLAB_BIN) + " --preset area-light --frames 2 2>" + quote(err) + " >/dev/null");
        CHECK(rc == 1);
        const std::string message = readText(err);
        CHECK(message.find("cannot open the X display") != std::string::npos);
        CHECK(message.find("xvfb-run") != std::string::npos);
    }
}
