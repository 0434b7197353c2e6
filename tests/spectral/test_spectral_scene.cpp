// Spectra in scene files (docs/scene-format.md#spectra): what is read, the errors (file, field,
// value), and the round trip through the scene writer.
#include "lightlab/errors.hpp"
#include "lightlab/spectral/colord_data.hpp"
#include "spectral_scene_helpers.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

Scene parse(const std::string& json) { return parseScene(json, "s.json"); }

/// Every expected part occurs in the message of parsing `json`.
void expectError(const std::string& json, const std::vector<std::string>& parts) {
    const std::string message = errorOf([&] { parse(json); });
    INFO(message);
    REQUIRE_FALSE(message.empty());
    for (const std::string& part : parts) CHECK(message.find(part) != std::string::npos);
}

}  // namespace

TEST_CASE("scene files: a scene without spectra has no spectral settings and writes none", "[scene]") {
    const Scene s = parse(oneLightScene(R"("intensity": [1, 0.5, 0.2])", R"("diffuse": [0.7, 0.2, 0.1])"));
    CHECK_FALSE(isSpectral(s));
    CHECK_FALSE(s.lights[0].spectrum);
    CHECK(sceneToJson(s).find("spectr") == std::string::npos);
}

TEST_CASE("scene files: a light's spectrum by name, blackbody, inline; a material's by TCS name", "[scene]") {
    const Scene s = parse(R"({"lights": [
        {"type": "point", "position": [0, 0, 5], "spectrum": "d65"},
        {"type": "directional", "direction": [0, 0, 1], "spectrum": "blackbody:2856"},
        {"type": "directional", "direction": [0, 1, 0], "spectrum": {"nm": [380, 580, 780], "values": [0, 2, 0]}}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS01", "specular": [0.5, 0.5, 0.5]}}]})");
    REQUIRE(isSpectral(s));
    CHECK(s.spectral->band == BandWidth::Nm1);
    CHECK(s.spectral->whiteBalance == WhiteBalance::None);
    // colord's D65 is 1 at 560 nm (CIE: 100), its value at 560 nm read back.
    CHECK(s.lights[0].spectrum->spectrum.at(560) == Approx(colord().illuminant("D65").at(560)));
    // Planck's law is 1 at 560 nm by its normalisation (docs/spectral.md#planck).
    CHECK(s.lights[1].spectrum->spectrum.at(560) == Approx(1.0).epsilon(1e-12));
    CHECK(s.lights[1].spectrum->source.kelvin == 2856);
    // Linear between the inline samples: halfway from 380 to 580 nm is 1.
    CHECK(s.lights[2].spectrum->spectrum.at(480) == Approx(1.0).epsilon(1e-12));
    CHECK(s.objects[0].material.diffuseSpectrum->spectrum.at(500) ==
          Approx(colord().testColourSample("TCS01").at(500)));
    CHECK_FALSE(s.objects[0].material.specularSpectrum);
}

TEST_CASE("scene files: a spectrum from a CGATS file next to the scene, by sample name", "[scene]") {
    ScratchDir dir("scene-file");
    writeFile(dir / "two.sp",
              "SPECT\nNUMBER_OF_FIELDS 4\nNUMBER_OF_SETS 2\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_380 SPEC_580 SPEC_780\n"
              "END_DATA_FORMAT\nBEGIN_DATA\nflat 0.5 0.5 0.5\nramp 0 0.5 1\nEND_DATA\n");
    const std::string scene = R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": "E"}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": {"file": "two.sp", "sample": "ramp"}}}]})";
    writeFile(dir / "s.json", scene);
    const Scene s = loadScene((dir / "s.json").string());
    CHECK(s.objects[0].material.diffuseSpectrum->spectrum.at(680) == Approx(0.75).epsilon(1e-12));
    // Without "sample" a file of two sets is ambiguous; an unknown sample is named.
    writeFile(dir / "a.json",
              R"({"objects": [{"shape": "sphere", "material": {"diffuse_spectrum": {"file": "two.sp"}}}]})");
    const std::string ambiguous = errorOf([&] { loadScene((dir / "a.json").string()); });
    CHECK(ambiguous.find("objects[0].material.diffuse_spectrum.file") != std::string::npos);
    CHECK(ambiguous.find("flat, ramp") != std::string::npos);
    writeFile(
        dir / "b.json",
        R"({"objects": [{"shape": "sphere", "material": {"diffuse_spectrum": {"file": "two.sp", "sample": "x"}}}]})");
    CHECK(errorOf([&] { loadScene((dir / "b.json").string()); }).find("\"x\" is not in \"two.sp\"") !=
          std::string::npos);
}

TEST_CASE("scene files: bad spectra are errors naming file, field and value", "[scene][malformed]") {
    const std::string sphere = R"(, "objects": [{"shape": "sphere"}]})";
    expectError(R"({"lights": [{"type": "point", "position": [0, 0, 5], "spectrum": "D66"}])" + sphere,
                {"s.json", "lights[0].spectrum", "\"D66\" is not a CIE illuminant", "D65"});
    expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": "blackbody:500"}])" + sphere,
                {"lights[0].spectrum", "blackbody:500", "[1000, 100000]"});
    expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": "blackbody:hot"}])" + sphere,
                {"lights[0].spectrum", "blackbody:hot"});
    expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": 3}])" + sphere,
                {"lights[0].spectrum", "3 is a number"});
    expectError(
        R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"nm": [380, 780], "values": [1]}}])" +
            sphere,
        {"lights[0].spectrum.values", "1 values for 2 wavelengths"});
    expectError(
        R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"nm": [400, 780], "values": [1, 1]}}])" +
            sphere,
        {"s.json", "lights[0].spectrum", "380"});
    expectError(
        R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"nm": [380, 780], "values": [1, "a"]}}])" +
            sphere,
        {"lights[0].spectrum.values", "\"a\""});
    expectError(
        R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"nm": [380, 780], "values": [1, -1]}}])" +
            sphere,
        {"lights[0].spectrum", "negative"});
    expectError(
        R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"file": "no-such.sp"}}])" + sphere,
        {"lights[0].spectrum.file", "no-such.sp"});
    expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": {"colour": 1}}])" + sphere,
                {"lights[0].spectrum.colour", "unknown field"});
    expectError(R"({"objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS99"}}]})",
                {"objects[0].material.diffuse_spectrum", "\"TCS99\" is not a test-colour sample", "TCS14"});
    expectError(R"({"objects": [{"shape": "sphere", "material": {"specular_spectrum": "D65"}}]})",
                {"objects[0].material.specular_spectrum", "\"D65\" is not a test-colour sample"});
    expectError(R"({"spectral": {"band_nm": 7}})", {"spectral.band_nm", "7 is not a band width", "1, 5, 10 or 20"});
    expectError(R"({"spectral": {"white_balance": "bradford"}})", {"spectral.adapted_to", "missing"});
    expectError(R"({"spectral": {"white_balance": "grey-world", "adapted_to": "A"}})",
                {"spectral.white_balance", "\"grey-world\"", "von-kries"});
    expectError(R"({"spectral": {"adapted_to": "A"}})", {"spectral.adapted_to", "without a white balance"});
    expectError(R"({"spectral": {"gamma": 2}})", {"spectral.gamma", "unknown field"});
}

TEST_CASE("scene files: with spectra, a colour without a spectrum must be grey", "[scene][malformed]") {
    expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "spectrum": "A"},
                   {"type": "directional", "direction": [0, 0, 1], "intensity": [1, 0.5, 0.5]}], "objects": [{"shape": "sphere"}]})",
                {"s.json", "lights[1].intensity", "[1, 0.5, 0.5]", "grey", "D65"});
    expectError(R"({"spectral": {}, "objects": [{"shape": "sphere", "material": {"diffuse": [0.7, 0.2, 0.1]}}]})",
                {"objects[0].material.diffuse", "[0.7, 0.2, 0.1]", "diffuse_spectrum"});
    expectError(R"({"spectral": {}, "ambient": [0.1, 0.1, 0.2], "objects": []})", {"ambient", "[0.1, 0.1, 0.2]"});
    // A grey colour is a constant reflectance, a grey light D65: accepted.
    CHECK(isSpectral(parse(R"({"spectral": {}, "ambient": [0.1, 0.1, 0.1],
        "lights": [{"type": "directional", "direction": [0, 0, 1], "intensity": [2, 2, 2]}],
        "objects": [{"shape": "sphere", "material": {"diffuse": [0.3, 0.3, 0.3], "specular": [0, 0, 0]}}]})")));
}

TEST_CASE("scene files: spectra and spectral settings survive the scene writer", "[scene]") {
    const std::string json =
        R"({"spectral": {"band_nm": 10, "white_balance": "von-kries", "adapted_to": "blackbody:3200.5",
        "ambient": "F11"},
      "ambient": [0.05, 0.05, 0.05],
      "lights": [{"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "intensity": [0.8, 0.6, 0.9], "spectrum": "F2"},
                 {"type": "area", "shape": "disk", "center": [0, 3, 0], "normal": [0, -1, 0], "radius": 0.5, "spectrum": {"nm": [380, 780], "values": [1, 3]}}],
      "objects": [{"shape": "sphere", "material": {"diffuse": [0.7, 0.5, 0.4], "diffuse_spectrum": "TCS05",
                   "specular_spectrum": {"nm": [380, 500, 780], "values": [0.2, 0.4, 0.3]}}}]})";
    const Scene a = parse(json);
    const std::string written = sceneToJson(a);
    const Scene b = parse(written);
    CHECK(sceneToJson(b) == written);
    REQUIRE(isSpectral(b));
    CHECK(b.spectral->band == BandWidth::Nm10);
    CHECK(b.spectral->whiteBalance == WhiteBalance::VonKries);
    CHECK(b.spectral->adaptedTo->source.kelvin == 3200.5);
    CHECK(b.spectral->ambient->source.name == "F11");
    CHECK(b.lights[0].spectrum->source.name == "F2");
    CHECK(b.lights[1].spectrum->spectrum.values() == std::vector<double>{1, 3});
    CHECK(b.objects[0].material.diffuseSpectrum->source.name == "TCS05");
    CHECK(b.objects[0].material.specularSpectrum->spectrum.at(440) == Approx(0.3).epsilon(1e-12));
    // The RGB model's colours stay beside the spectra.
    CHECK(b.objects[0].material.diffuse == Color(0.7, 0.5, 0.4));
    CHECK(written.find("\"spectrum\": \"F2\"") != std::string::npos);
}
