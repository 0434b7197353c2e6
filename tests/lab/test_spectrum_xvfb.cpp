// The spectrum tab end to end (docs/spectral.md#in-the-lab): on the metamerism preset, in both
// languages, the tab draws its three plots and every curve of the pinned chip; the numbers it shows
// are the inspector's (both the model per wavelength, E34), the XYZ is colorimetry's, the text stays
// inside its windows, and a scene without spectra has no such tab.
#include <catch2/catch.hpp>

#include "lab_process.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"

using namespace lab_process;
using Json = nlohmann::json;

TEST_CASE("the spectrum tab draws the pinned chip's curves and the model per wavelength's XYZ and RGB",
          "[lab][xvfb][spectrum]") {
    // The left chip (TCS01) of scenes/13-metamerism.json, 512 × 512: world x = -0.95 is pixel 142.
    const int px = 142, py = 256;
    std::vector<Json> script;
    for (const char* lang : {"en", "de"}) {
        script.push_back(act("set_lang", {{"lang", lang}}));
        script.push_back(act("set_preset", {{"name", "metamerism"}}));
        script.push_back(act("pin", {{"x", px}, {"y", py}}));
        script.push_back(act("tab", {{"name", "spectrum"}}));
        script.push_back(act("wait_frames", {{"n", 3}}));
        script.push_back(act("dump_state", {{"file", tempPath(std::string("spectrum_") + lang + ".json")}}));
    }
    script.push_back(act("set_preset", {{"name", "colored-specular"}}));
    script.push_back(act("wait_frames", {{"n", 2}}));
    script.push_back(act("dump_state", {{"file", tempPath("spectrum_rgb.json")}}));
    script.push_back(act("quit"));
    REQUIRE(runScript("spectrum_tab", script, "--window 1024x768") == 0);

    const lightlab::SampledObserver observer(lightlab::sharedColordData().cmf(), lightlab::BandWidth::Nm1);
    const lightlab::Xyz tcs01 = lightlab::surfaceXyz(lightlab::sharedColordData().testColourSample("TCS01"),
                                                     lightlab::sharedColordData().illuminant("D65"), observer);
    const double expected[3] = {tcs01.X, tcs01.Y, tcs01.Z};
    for (const char* lang : {"en", "de"}) {
        INFO("language " << lang);
        const Json d = readJson(tempPath(std::string("spectrum_") + lang + ".json"));
        const Json& s = d["spectrum"];
        REQUIRE(s["spectral"] == true);
        CHECK(s["tab_drawn"] == true);
        CHECK(s["plots_drawn"] == 3);
        // x̄ ȳ z̄, the lamp, r_d, r_s and both products with the lamp: eight curves, all drawn.
        CHECK(s["curves"].size() == 8);
        CHECK(s["curves_drawn"].size() == 8);
        REQUIRE(s["pixel"].is_object());
        CHECK(s["pixel"]["object"] == "TCS01");
        // The chip's XYZ: colorimetry's surface XYZ of TCS01 under D65 (white Y = 100, E28), lit head-on
        // by a light of luminance 1, on the scale white Y = 1.
        for (int c = 0; c < 3; ++c) CHECK(s["pixel"]["xyz"][c].get<double>() == Approx(expected[c] / 100).margin(1e-9));
        // The tab and the inspector show the same numbers: both the model per wavelength.
        const Json& values = d["inspector"]["values"];
        for (int c = 0; c < 3; ++c) {
            CHECK(s["pixel"]["rgb_spectral"][c].get<double>() == Approx(values["total"][c].get<double>()).margin(1e-9));
        }
        // The RGB model beside it: the file's r_d (0.3, 0.2, 0.18) lit head-on by white 1.
        CHECK(s["pixel"]["rgb_model"][0].get<double>() == Approx(0.3).margin(1e-9));
        CHECK(s["lights"][0]["cct_k"].get<double>() == Approx(6504).margin(5));
        CHECK(d["missing_translations"].empty());
        // The tab's own text (the Images panel, "###bottom", and its children) and the inspector's note on
        // the model per wavelength ("###inspector") are whole and apart; the
        // vector labels of the 3D view and the cross-section are the legibility sweep's.
        const Json& leg = d["legibility"];
        auto inImages = [](const Json& item) {
            const Json& first = item.is_array() ? item[0] : item;
            const std::string window = first["window"].get<std::string>();
            return window.find("###bottom") != std::string::npos || window.find("###inspector") != std::string::npos;
        };
        for (const char* fault : {"clipped", "cut_off_windows", "overlapping"})
            for (const Json& item : leg[fault]) {
                INFO(fault << ": " << item.dump());
                CHECK_FALSE(inImages(item));
            }
        CHECK(leg["text_items"].get<int>() > 10);
    }
    const Json rgb = readJson(tempPath("spectrum_rgb.json"));
    CHECK(rgb["spectrum"]["spectral"] == false);
}
