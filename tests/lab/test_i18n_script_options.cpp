// Translations, the script format and the lab's command line.
#include <catch2/catch.hpp>

#include <set>

#include "app/i18n/i18n.hpp"
#include "app/script/script.hpp"
#include "app/state/lab_options.hpp"
#include "lightlab/errors.hpp"

using namespace lightlab::lab;

TEST_CASE("every text has English and German with the same placeholders and keys are unique", "[lab][i18n]") {
    std::set<std::string> keys;
    for (const auto& e : translationTable()) {
        INFO(e.key);
        CHECK(keys.insert(e.key).second);
        CHECK(std::string(e.en).size() > 0);
        CHECK(std::string(e.de).size() > 0);
        CHECK(placeholdersOf(e.en) == placeholdersOf(e.de));
    }
    CHECK(keys.size() > 200);
}

TEST_CASE("the translator falls back to the key and remembers what was missing", "[lab][i18n]") {
    Translator tr(Lang::De);
    CHECK(std::string(tr("menu.file")) == "Datei");
    CHECK(std::string(tr.in(Lang::En, "menu.file")) == "File");
    CHECK(std::string(tr("no.such.key")) == "no.such.key");
    CHECK(tr.missing().count("no.such.key") == 1);
}

TEST_CASE("format fills numbered placeholders in any order and repeated", "[lab][i18n]") {
    CHECK(format("{1} and {0}, {1}", {"a", "b"}) == "b and a, b");
    CHECK(format("no placeholders", {"x"}) == "no placeholders");
    CHECK(num(0.5) == "0.500");
    CHECK(num(1.25e-5) == "1.25e-05");
    CHECK(num(0) == "0");
    CHECK(numShort(16.0) == "16");
    CHECK(vec3Text(1, 0, -0.25) == "(1.000, 0, -0.250)");
    // The parts of one vector alike: 3 decimals each, never a small one in 3 significant digits.
    CHECK(vec3Text(-0.000755, 0.4834, 0.876) == "(-0.001, 0.483, 0.876)");
    CHECK(vec3Text(-0.0001, 0.5, 0.5) == "(0.000, 0.500, 0.500)");
    // Angles: one decimal.
    CHECK(degreesText(35.9394) == "35.9°");
    CHECK(numDegrees(-0.04) == "0.0");
}

TEST_CASE("a script is JSON lines and comments and blank lines are skipped", "[lab][script]") {
    const auto actions =
        parseScript("# a comment\n\n{\"action\": \"pin\", \"x\": 3, \"y\": 4}\n{\"action\":\"quit\"}\n", "s.jsonl");
    REQUIRE(actions.size() == 2);
    CHECK(actions[0].line == 3);
    CHECK(actions[0].action == "pin");
    CHECK(actions[0].args["x"] == 3);
    CHECK(actions[1].action == "quit");
}

TEST_CASE("a bad script line is an error naming the file and the line and what was expected", "[lab][script]") {
    try {
        parseScript("{\"action\": \"pin\", \"x\": 1, \"y\": 1}\n{\"action\": \"pinn\"}\n", "demo.jsonl");
        FAIL("no error");
    } catch (const lightlab::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("demo.jsonl") != std::string::npos);
        CHECK(m.find("line 2") != std::string::npos);
        CHECK(m.find("\"pinn\" is not an action") != std::string::npos);
        CHECK(m.find("dump_state") != std::string::npos);  // lists what exists
    }
    CHECK_THROWS_AS(parseScript("not json\n", "x.jsonl"), lightlab::InputError);
    CHECK_THROWS_AS(parseScript("[1, 2]\n", "x.jsonl"), lightlab::InputError);
    CHECK_THROWS_AS(loadScript("/nonexistent/script.jsonl"), lightlab::InputError);
}

TEST_CASE("the views action refuses a key it does not know, naming it", "[lab][script]") {
    // Every key the action documents is accepted.
    CHECK(parseScript("{\"action\": \"views\", \"vector_field\": true, \"field_grid\": [4, 3], \"field_r\": true, "
                      "\"arrow_scale\": 2, \"inset\": false, \"inset_orbit\": [0, 0], \"lobe_comparison\": true, "
                      "\"difference\": \"linear\"}\n",
                      "v.jsonl")
              .size() == 1);
    try {
        parseScript("{\"action\": \"wait_frames\", \"n\": 1}\n{\"action\": \"views\", \"vector_feild\": true}\n",
                    "views.jsonl");
        FAIL("no error");
    } catch (const lightlab::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("views.jsonl") != std::string::npos);
        CHECK(m.find("line 2.vector_feild") != std::string::npos);
        CHECK(m.find("is not a key of \"views\"") != std::string::npos);
        CHECK(m.find("vector_field") != std::string::npos);  // lists what exists
    }
}

TEST_CASE("the lab's options", "[lab][options]") {
    const LabOptions o =
        parseLabOptions({"--preset", "phong-table", "--lang", "de", "--screenshot", "a.png", "--window", "1024x768"});
    CHECK(o.preset == "phong-table");
    CHECK(o.lang == Lang::De);
    CHECK(o.screenshot == "a.png");
    CHECK(o.frames == 5);  // a screenshot without --frames renders a few frames first
    CHECK(o.windowWidth == 1024);
    CHECK(o.windowHeight == 768);
    CHECK(parseLabOptions({"--frames", "12", "--screenshot", "b.png"}).frames == 12);
    CHECK_THROWS_AS(parseLabOptions({"--lang", "fr"}), lightlab::InputError);
    CHECK_THROWS_AS(parseLabOptions({"--frames", "0"}), lightlab::InputError);
    CHECK_THROWS_AS(parseLabOptions({"--frames"}), lightlab::InputError);
    CHECK_THROWS_AS(parseLabOptions({"--window", "big"}), lightlab::InputError);
    CHECK_THROWS_AS(parseLabOptions({"--bogus"}), lightlab::InputError);
    CHECK_THROWS_AS(parseLabOptions({"--preset", "a", "--scene", "b.json"}), lightlab::InputError);
}
