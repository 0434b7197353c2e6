// Malformed CGATS and spectral files: each is rejected with a message naming the file, the line, the
// field and the value.
#include "lightlab/errors.hpp"
#include "lightlab/spectral/cgats_file.hpp"
#include "lightlab/spectral/spectral_table.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

namespace {

/// A spectral file with the given fields and one data line (lines: 1 SPECT, 2 NUMBER_OF_FIELDS,
/// 3 BEGIN_DATA_FORMAT, 4 fields, 5 END_DATA_FORMAT, 6 BEGIN_DATA, 7 values, 8 END_DATA).
std::string sp(const std::string& fields, const std::string& values, int nFields) {
    return "SPECT\nNUMBER_OF_FIELDS " + std::to_string(nFields) + "\nBEGIN_DATA_FORMAT\n" + fields +
           "\nEND_DATA_FORMAT\nBEGIN_DATA\n" + values + "\nEND_DATA\n";
}

}  // namespace

TEST_CASE("malformed spectral files are rejected with the line and the field and the value", "[cgats][malformed]") {
    struct Case {
        const char* what;
        std::string text;
        SpectrumUse use;
        std::vector<std::string> expected;  // substrings of the message
    };
    const std::string f3 = "SPEC_380 SPEC_580 SPEC_780";
    const Case cases[] = {
        {"empty", "", SpectrumUse::Emission, {"bad.sp", "is empty"}},
        {"no identifier",
         "NUMBER_OF_FIELDS 3\nBEGIN_DATA_FORMAT\n",
         SpectrumUse::Emission,
         {"line 1", "not a CGATS file identifier"}},
        {"unterminated quote", "SPECT\nDESCRIPTOR \"lamp\n", SpectrumUse::Emission, {"line 2", "no closing quote"}},
        {"no BEGIN_DATA_FORMAT",
         "SPECT\nNUMBER_OF_FIELDS 3\n",
         SpectrumUse::Emission,
         {"line 2", "without BEGIN_DATA_FORMAT"}},
        {"no END_DATA_FORMAT",
         "SPECT\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_780\n",
         SpectrumUse::Emission,
         {"line 3", "without END_DATA_FORMAT"}},
        {"no BEGIN_DATA",
         "SPECT\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_780\nEND_DATA_FORMAT\n",
         SpectrumUse::Emission,
         {"line 4", "without BEGIN_DATA"}},
        {"no END_DATA",
         "SPECT\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_780\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1\n",
         SpectrumUse::Emission,
         {"line 6", "without END_DATA"}},
        {"field count differs",
         sp(f3, "1 1 1", 4),
         SpectrumUse::Emission,
         {"line 2, NUMBER_OF_FIELDS", "4 fields declared", "has 3"}},
        {"field twice",
         sp("SPEC_380 SPEC_380", "1 1", 2),
         SpectrumUse::Emission,
         {"line 4", "'SPEC_380' is listed twice"}},
        {"short set", sp(f3, "1 1", 3), SpectrumUse::Emission, {"line 8", "set 1", "2 of 3 values"}},
        {"sets declared differ",
         "SPECT\nNUMBER_OF_SETS 2\nBEGIN_DATA_FORMAT\n" + f3 + "\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"line 2, NUMBER_OF_SETS", "2 sets declared", "hold 1"}},
        {"text after END_DATA",
         sp(f3, "1 1 1", 3) + "BEGIN_DATA\n",
         SpectrumUse::Emission,
         {"line 9", "after END_DATA"}},
        {"value not a number",
         sp(f3, "1 x 1", 3),
         SpectrumUse::Emission,
         {"line 7, SPEC_580", "'x' is not a number", "580 nm"}},
        {"NaN value",
         sp(f3, "1 nan 1", 3),
         SpectrumUse::Emission,
         {"line 7, SPEC_580", "spectral power nan is not finite"}},
        {"infinite value",
         sp(f3, "1 1e999 1", 3),
         SpectrumUse::Emission,
         {"line 7, SPEC_580", "'1e999' is not a number"}},
        {"negative power",
         sp(f3, "1 -0.25 1", 3),
         SpectrumUse::Emission,
         {"line 7, SPEC_580", "spectral power -0.25 at 580 nm is negative"}},
        {"negative reflectance",
         sp(f3, "0.5 0.5 -1", 3),
         SpectrumUse::Reflectance,
         {"line 7, SPEC_780", "reflectance -1 at 780 nm is negative"}},
        {"wavelengths not increasing",
         sp("SPEC_380 SPEC_700 SPEC_600 SPEC_780", "1 1 1 1", 4),
         SpectrumUse::Emission,
         {"line 7, SPEC_600", "wavelength 600 nm does not increase", "follows 700 nm"}},
        {"a single sample",
         sp("SPEC_560", "1", 1),
         SpectrumUse::Emission,
         {"line 7, set 1", "1 sample(s)", "at least two"}},
        {"range 400-700 nm",
         sp("SPEC_400 SPEC_700", "1 1", 2),
         SpectrumUse::Emission,
         {"line 7, set 1", "covers 400 to 700 nm", "380 nm or below to 780 nm or above"}},
        {"range ends at 700 nm", sp("SPEC_380 SPEC_700", "1 1", 2), SpectrumUse::Reflectance, {"covers 380 to 700 nm"}},
        {"no power", sp(f3, "0 0 0", 3), SpectrumUse::Emission, {"line 7, set 1", "no power between 380 and 780 nm"}},
        {"no spectral field", sp("SAMPLE_ID", "a", 1), SpectrumUse::Emission, {"line 3", "no SPEC_<nm> field"}},
        {"bad SPEC_ name",
         sp("SPEC_38x SPEC_780", "1 1", 2),
         SpectrumUse::Emission,
         {"line 3, field SPEC_38x", "SPEC_<wavelength in nm>"}},
        {"bands differ",
         "SPECT\nSPECTRAL_START_NM 380\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 4\nBEGIN_DATA_FORMAT\n" + f3 +
             "\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"line 4, SPECTRAL_BANDS", "4 bands declared", "3 SPEC_ fields"}},
        {"names contradict the range",
         "SPECT\nSPECTRAL_START_NM 380\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 3\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_600 "
         "SPEC_780\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"field SPEC_600", "names 600 nm", "put 580 nm there"}},
        {"start not a number",
         "SPECT\nSPECTRAL_START_NM abc\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 3\nBEGIN_DATA_FORMAT\n" + f3 +
             "\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"line 2, SPECTRAL_START_NM", "'abc' is not a number"}},
        {"end missing",
         "SPECT\nSPECTRAL_START_NM 380\nSPECTRAL_BANDS 3\nBEGIN_DATA_FORMAT\n" + f3 +
             "\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"SPECTRAL_END_NM: missing"}},
        {"end below start",
         "SPECT\nSPECTRAL_START_NM 780\nSPECTRAL_END_NM 380\nSPECTRAL_BANDS 3\nBEGIN_DATA_FORMAT\n" + f3 +
             "\nEND_DATA_FORMAT\nBEGIN_DATA\n1 1 1\nEND_DATA\n",
         SpectrumUse::Emission,
         {"line 3, SPECTRAL_END_NM", "380 nm is not above SPECTRAL_START_NM 780 nm"}},
        {"NUL byte in a field name",
         sp(std::string("SPEC_380 SPEC_\0\x36 SPEC_780", 25), "1 1 1", 3),
         SpectrumUse::Emission,
         {"line 3, field SPEC_\\x006", "is not SPEC_<wavelength in nm>"}},
        {"control character in a sample name",
         sp("SAMPLE_ID SPEC_400 SPEC_700",
            "\"a\x01"
            "b\" 1 1",
            3),
         SpectrumUse::Emission,
         {"line 7, a\\x01b", "covers 400 to 700 nm"}},
        {"NUL byte in a value",
         sp(f3, std::string("1 \0 1", 5), 3),
         SpectrumUse::Emission,
         {"line 7, SPEC_580", "'\\x00' is not a number"}},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const std::string message = test::errorOf([&] { spectraFromCgats(parseCgats(c.text, "bad.sp"), c.use); });
        INFO(message);
        REQUIRE_FALSE(message.empty());
        CHECK(message.rfind("bad.sp", 0) == 0);  // the file comes first
        const bool nanInMessage = message.find("nan") != std::string::npos;
        CHECK((!nanInMessage || std::string(c.what) == "NaN value"));
        for (const auto& part : c.expected) CHECK(message.find(part) != std::string::npos);
    }
}

TEST_CASE("negative values are allowed only for basis functions", "[cgats][malformed]") {
    const std::string text = sp("SPEC_380 SPEC_580 SPEC_780", "1 -2 3", 3);
    CHECK_NOTHROW(spectraFromCgats(parseCgats(text, "basis.cmf"), SpectrumUse::Basis));
    CHECK_THROWS_AS(spectraFromCgats(parseCgats(text, "basis.cmf"), SpectrumUse::ColourMatching), InputError);
}

TEST_CASE("inline samples (wavelengths and values) obey the same rules and name the field", "[cgats][malformed]") {
    auto error = [](std::vector<double> nm, std::vector<double> v) {
        return test::errorOf(
            [&] { checkedSpectrum(nm, v, SpectrumUse::Emission, "scene.json", "lights[0].spectrum"); });
    };
    CHECK(error({380, 780}, {1, 1}).empty());
    CHECK(error({380, 500, 450, 780}, {1, 1, 1, 1})
              .find("scene.json: lights[0].spectrum[2]: wavelength 450 nm does not increase") == 0);
    CHECK(error({380, 780}, {1, -1}).find("lights[0].spectrum[1]: spectral power -1 at 780 nm is negative") !=
          std::string::npos);
    CHECK(error({380, 780}, {1, std::nan("")}).find("lights[0].spectrum[1]: spectral power nan is not finite") !=
          std::string::npos);
    CHECK(error({380, 780}, {1}).find("2 wavelengths but 1 values") != std::string::npos);
    CHECK(error({550}, {1}).find("1 sample(s)") != std::string::npos);
    CHECK(error({400, 780}, {1, 1}).find("covers 400 to 780 nm") != std::string::npos);
}

TEST_CASE("a missing file or a folder is an error naming it", "[cgats][malformed]") {
    test::ScratchDir dir("missing");
    const std::string missing = (dir / "no-such.sp").string();
    CHECK(test::errorOf([&] { loadCgats(missing); }).find(missing + ": no such file") == 0);
    CHECK(test::errorOf([&] { loadCgats(dir.string()); }).find("is a folder") != std::string::npos);
}

TEST_CASE("every prefix of a real file loads or is an InputError and never another exception", "[cgats][malformed]") {
    std::ifstream in(test::colord().dir() / "ref/CIE-TCS.sp", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    int rejected = 0, loaded = 0;
    for (std::size_t n = 0; n < bytes.size(); n += 13) {
        try {
            spectraFromCgats(parseCgats(bytes.substr(0, n), "prefix.sp"), SpectrumUse::Reflectance);
            ++loaded;
        } catch (const InputError& e) {
            CHECK(std::string(e.what()).rfind("prefix.sp", 0) == 0);
            ++rejected;
        }
    }
    CHECK(rejected > 0);
    CHECK(loaded == 0);  // a prefix lacks END_DATA, which comes last
}
