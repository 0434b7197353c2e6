// fuzz_spectrum's inputs replayed in ctest (docs/numerics.md, "Fuzzing"): colord's real tables, the
// seeds of fuzz/corpus/spectrum/ and every input of fuzz/regressions/spectrum/ go through the property
// check the libFuzzer target runs (fuzz/harness/spectrum_check.cpp), and mutations of them too.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "fuzz_checks.hpp"
#include "spectral_test_helpers.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> filesIn(const std::vector<fs::path>& folders) {
    std::vector<fs::path> files;
    for (const fs::path& folder : folders) {
        if (!fs::is_directory(folder)) continue;
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.is_regular_file() && entry.path().extension() != ".md") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

void check(const std::vector<std::uint8_t>& bytes, const std::string& what) {
    try {
        fuzzcheck::checkSpectrumText(bytes.data(), bytes.size());
    } catch (const fuzzcheck::Violation& v) {
        FAIL(what << ": property violated: " << v.what());
    }
}

}  // namespace

TEST_CASE("fuzz_spectrum: colord's tables and every spectrum corpus and regression input keep the property",
          "[fuzz][cgats]") {
    const fs::path source = LIGHTLAB_SOURCE_DIR;
    const fs::path colord = lightlab::test::colord().dir();
    const auto files = filesIn({colord / "cmf", colord / "illuminant", colord / "ref", source / "fuzz/corpus/spectrum",
                                source / "fuzz/regressions/spectrum"});
    REQUIRE(files.size() >= 25);
    for (const fs::path& f : files) check(readBytes(f), f.string());
}

TEST_CASE("fuzz_spectrum: single-byte mutations of a corpus file keep the property", "[fuzz][cgats]") {
    // A deterministic stand-in for the fuzzer where clang is absent: every byte of a seed replaced by
    // a few characters that matter to the format.
    const auto seed = readBytes(fs::path(LIGHTLAB_SOURCE_DIR) / "fuzz/corpus/spectrum/samples-crlf.sp");
    REQUIRE_FALSE(seed.empty());
    int n = 0;
    for (std::size_t i = 0; i < seed.size(); ++i)
        for (std::uint8_t c : {'\0', '"', '#', '-', '9', ' ', '\n', 'e'}) {
            auto m = seed;
            m[i] = c;
            check(m, "byte " + std::to_string(i) + " set to " + std::to_string(int(c)));
            ++n;
        }
    CHECK(n == int(seed.size()) * 8);
}
