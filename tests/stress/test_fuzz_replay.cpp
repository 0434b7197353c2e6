// The fuzzers' inputs replayed in ctest (docs/numerics.md, "Fuzzing"): every seed of every corpus and
// every input that once broke a property (fuzz/regressions/<target>/, one file per finding) goes
// through the same property check the libFuzzer target runs, here built with the project's compiler.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "fuzz_checks.hpp"
#include "lightlab/errors.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = LIGHTLAB_SOURCE_DIR;

std::vector<std::uint8_t> readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The files of the given folders (those that exist), sorted, so a failure names the same file each run.
std::vector<fs::path> filesIn(const std::vector<fs::path>& folders, const std::string& extension = "") {
    std::vector<fs::path> files;
    for (const fs::path& folder : folders) {
        if (!fs::is_directory(folder)) continue;
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.is_regular_file() && (extension.empty() || entry.path().extension() == extension))
                files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

template <class Check> int replay(const std::vector<fs::path>& files, Check check) {
    int count = 0;
    for (const fs::path& file : files) {
        const auto bytes = readBytes(file);
        INFO("input " << file.string());
        try {
            check(bytes.data(), bytes.size());
        } catch (const fuzzcheck::Violation& v) {
            FAIL_CHECK("property violated: " << v.what());
        }
        ++count;
    }
    return count;
}

}  // namespace

TEST_CASE("fuzz_scene: the presets, the bad scenes and every scene corpus and regression input",
          "[stress][fuzz][scene]") {
    const int n =
        replay(filesIn({kSource / "scenes"}, ".json"), fuzzcheck::checkSceneText) +
        replay(filesIn({kSource / "fuzz/corpus/scene", kSource / "fuzz/regressions/scene"}), fuzzcheck::checkSceneText);
    CHECK(n >= 10);  // the presets alone are more: the folders were found
}

TEST_CASE("fuzz_ies: the real IES files and every IES corpus and regression input", "[stress][fuzz][ies]") {
    const int n =
        replay(filesIn({kSource / "data/ies"}, ".ies"), fuzzcheck::checkIesText) +
        replay(filesIn({kSource / "fuzz/corpus/ies", kSource / "fuzz/regressions/ies"}), fuzzcheck::checkIesText);
    CHECK(n >= 10);
}

TEST_CASE("fuzz_shading: every shading corpus and regression input", "[stress][fuzz][shading]") {
    const int n = replay(filesIn({kSource / "fuzz/corpus/shading", kSource / "fuzz/regressions/shading"}),
                         fuzzcheck::checkExplainedShading);
    CHECK(n >= 4);
}

TEST_CASE("fuzz_fast: every fast-shading corpus and regression input", "[stress][fuzz][fast]") {
    if (!fuzzcheck::fastShadingAvailable()) {
        WARN("the fast path is not built: nothing to replay");
        return;
    }
    const int n =
        replay(filesIn({kSource / "fuzz/corpus/fast", kSource / "fuzz/regressions/fast"}), fuzzcheck::checkFastShading);
    CHECK(n >= 4);
}

TEST_CASE("the fuzz checks can fail: a broken property is reported, not swallowed", "[stress][fuzz][meta]") {
    // An InputError without a field for JSON text is what the scene property forbids...
    CHECK_THROWS_AS(
        fuzzcheck::requireClearInputError(lightlab::InputError("fuzz.json", "", "something is wrong"), "fuzz.json"),
        fuzzcheck::Violation);
    // ...and any other exception type too.
    CHECK_THROWS_AS(fuzzcheck::requireClearInputError(std::runtime_error("boom"), "fuzz.json"), fuzzcheck::Violation);
    // A clear one passes.
    CHECK_NOTHROW(fuzzcheck::requireClearInputError(
        lightlab::InputError("fuzz.json", "lights[0].cutoff_deg", "200 is out of range, expected (0, 180]"),
        "fuzz.json"));
}
