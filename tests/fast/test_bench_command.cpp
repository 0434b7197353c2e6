// `lightlab bench` as scripts use it (the CSV contract is in docs/design.md): the contract columns,
// one row per scene, path and variant, the exact variant named "exact", and the pictures written. Run with
// --smoke (tiny images): this checks the pipeline, never a speed.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
}

int run(const std::string& command) { return std::system(command.c_str()); }

}  // namespace

TEST_CASE("lightlab bench --smoke writes the contract CSV, the growth CSV and both pictures", "[fast][bench]") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lightlab-bench-test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string csv = (dir / "out.csv").string(), png = (dir / "out.png").string();
    const std::string command = std::string(LIGHTLAB_BIN) + " bench --smoke --csv " + csv + " --plot " + png + " > " +
                                (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
    REQUIRE(run(command) == 0);

    std::ifstream in(csv);
    std::string header;
    REQUIRE(std::getline(in, header));
    const std::string contract =
        "scene,path,variant,threads,pixel_lights_per_s,ns_per_pixel_light,max_abs_err,rms_err,"
        "max_level_diff,speedup_vs_naive";
    CHECK(header.rfind(contract, 0) == 0);
    const auto columns = splitCsvLine(header);
    std::set<std::string> keys, paths;
    bool s1Exact = false, s1Naive = false;
    std::string line;
    while (std::getline(in, line)) {
        const auto cells = splitCsvLine(line);
        REQUIRE(cells.size() == columns.size());
        INFO(line);
        CHECK(keys.insert(cells[0] + "," + cells[1] + "," + cells[2]).second);  // one row per scene, path, variant
        paths.insert(cells[1]);
        CHECK(std::stod(cells[4]) > 0);                                                 // pixel_lights_per_s
        CHECK(std::stod(cells[5]) == Approx(1e9 / std::stod(cells[4])).epsilon(1e-4));  // ns per pixel-light
        CHECK(std::stoi(cells[3]) >= 1);
        if (cells[0] == "S1" && cells[1] == "fast" && cells[2] == "exact") {
            s1Exact = true;
            CHECK(std::stoi(cells[8]) <= 1);  // the exact variant: ≤ 1 level off the cone edges
            CHECK(!cells[9].empty());         // a naive baseline was measured in the same run
        }
        if (cells[0] == "S1" && cells[1] == "naive") {
            s1Naive = true;
            CHECK(std::stod(cells[9]) == Approx(1.0));
        }
        if (cells[1] == "explained" && cells[2] == "double") CHECK(std::stod(cells[6]) == 0);  // it is the reference
    }
    CHECK(s1Exact);
    CHECK(s1Naive);
    CHECK(paths == std::set<std::string>{"naive", "explained", "fast"});

    std::ifstream growth((dir / "out-growth.csv").string());
    std::string growthHeader;
    REQUIRE(std::getline(growth, growthHeader));
    CHECK(growthHeader.rfind("kind,path,variant,threads,lights,width,height", 0) == 0);
    int growthRows = 0;
    while (std::getline(growth, line)) ++growthRows;
    CHECK(growthRows >= 4);

    // S1-spectral's band widths and its RGB model against the spectral model at 1 nm (ΔE00, time).
    std::ifstream bands((dir / "out-spectral.csv").string());
    std::string bandHeader;
    REQUIRE(std::getline(bands, bandHeader));
    CHECK(bandHeader ==
          "scene,model,band_nm,width,height,covered_pixels,lights,seconds_per_frame,ns_per_pixel_light,"
          "mean_delta_e00,max_delta_e00");
    std::map<std::string, double> meanDeltaE;
    for (std::string line; std::getline(bands, line);) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        REQUIRE(cells.size() == 11);
        CHECK(std::stod(cells[7]) > 0);  // timed
        meanDeltaE[cells[1] + cells[2]] = std::stod(cells[9]);
    }
    REQUIRE(meanDeltaE.size() == 5);
    CHECK(meanDeltaE.at("spectral1") == 0);  // the reference itself
    // A line spectrum (the F2 and F11 spots) summed in coarser bands misses more of its lines.
    CHECK(meanDeltaE.at("spectral5") < meanDeltaE.at("spectral20"));
    CHECK(meanDeltaE.at("rgb0") > 0);
    for (const auto& picture : {dir / "out.png", dir / "out-growth.png", dir / "out-spectral.png"}) {
        REQUIRE(std::filesystem::exists(picture));
        std::ifstream f(picture, std::ios::binary);
        char magic[8] = {};
        f.read(magic, 8);
        CHECK(std::string(magic + 1, 3) == "PNG");
    }
    // The table goes to stdout, with the summary.
    std::ifstream out((dir / "stdout.txt").string());
    const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    CHECK(text.find("S1, exact:") != std::string::npos);
    CHECK(text.find("arithmetic bound") != std::string::npos);
    // The divider's measured rates and the bound they set for S1's exact kernel.
    const std::size_t divider = text.find("divider bound: ");
    REQUIRE(divider != std::string::npos);
    const std::string dividerLine = text.substr(divider, text.find('\n', divider) - divider);
    CHECK(dividerLine.find("square roots/s") != std::string::npos);
    CHECK(dividerLine.find("G pixel-light/s") != std::string::npos);
    CHECK(dividerLine.find(" 0.000 G") == std::string::npos);  // every rate was measured
    CHECK(text.find("conditions: ") != std::string::npos);
    // The spectral S1 timed in pairs with S1: a measured, positive share of S1's rate.
    const std::size_t paired = text.find("spectral S1 against S1, in pairs:");
    REQUIRE(paired != std::string::npos);
    const std::string pairedLine = text.substr(paired, text.find('\n', paired) - paired);
    CHECK(pairedLine.find("median of 2 A-B-B-A rounds") != std::string::npos);
    const std::size_t percent = pairedLine.find('%');
    REQUIRE(percent != std::string::npos);
    const std::size_t number = pairedLine.find_last_of(' ', percent) + 1;
    CHECK(std::stod(pairedLine.substr(number, percent - number)) > 0);
}

TEST_CASE("lightlab bench rejects what it does not know", "[fast][bench]") {
    CHECK(run(std::string(LIGHTLAB_BIN) + " bench --frobnicate > /dev/null 2>&1") != 0);
    CHECK(run(std::string(LIGHTLAB_BIN) + " bench --threads zero > /dev/null 2>&1") != 0);
    CHECK(run(std::string(LIGHTLAB_BIN) + " bench --smoke --no-growth /nonexistent/scene.json > /dev/null 2>&1") != 0);
}
