// `lightlab bench` includes the photometry studies (docs/photometry.md#in-the-benchmark): beside its --csv and --plot files it
// writes the area-estimator convergence and the interpolation study as CSV (the columns documented in
// docs/photometry.md, "In the benchmark") and PNG, and prints a short table with the measured slopes.
// The rates themselves are asserted by test_area_sampling.cpp and test_interpolation.cpp.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "photometry_test_helpers.hpp"

#if defined(LIGHTLAB_EXECUTABLE) && defined(LIGHTLAB_BENCH_BUILT)
namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

/// A PNG file: its signature and the width and height of its IHDR chunk.
bool isPng(const std::string& path, int& width, int& height) {
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 24> head{};
    if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return false;
    const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (int i = 0; i < 8; ++i)
        if (head[std::size_t(i)] != signature[i]) return false;
    width = (head[16] << 24) | (head[17] << 16) | (head[18] << 8) | head[19];
    height = (head[20] << 24) | (head[21] << 16) | (head[22] << 8) | head[23];
    return true;
}

}  // namespace

TEST_CASE(
    "lightlab bench writes the photometry CSVs with their columns and PNGs beside its outputs and prints the slopes",
    "[bench][photometry]") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lightlab-bench-photometry-test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "plots");
    const std::string csv = (dir / "run.csv").string(), png = (dir / "plots" / "run.png").string();
    const std::string out = (dir / "stdout.txt").string();
    const std::string command = std::string("\"") + LIGHTLAB_EXECUTABLE + "\" bench --smoke --no-growth --csv \"" +
                                csv + "\" --plot \"" + png + "\" > \"" + out + "\" 2> /dev/null";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);

    // The CSVs next to --csv, the pictures next to --plot (which may be another folder).
    const std::string areaCsv = (dir / "run-photometry-area-convergence.csv").string();
    const std::string interpCsv = (dir / "run-photometry-interpolation.csv").string();
    const auto area = readCsv(areaCsv), interp = readCsv(interpCsv);
    REQUIRE(area.size() > 1);
    REQUIRE(interp.size() > 1);
    CHECK(area[0] == std::vector<std::string>{"configuration", "estimator", "samples", "trials", "rms_relative_error",
                                              "ns_per_estimate", "exact"});
    CHECK(interp[0] == std::vector<std::string>{"interpolation", "step_deg", "table_entries", "rms_error", "max_error",
                                                "relative_rms_error", "ns_per_sample"});

    // Every configuration has the closed form (error 0) and each of the three estimators at several N,
    // with a positive error and the same exact value on every row.
    std::map<std::string, std::set<std::string>> estimators;
    std::map<std::string, double> exact;
    for (std::size_t i = 1; i < area.size(); ++i) {
        const auto& r = area[i];
        INFO(areaCsv << " row " << i);
        REQUIRE(r.size() == 7);
        estimators[r[0]].insert(r[1]);
        const double e = std::stod(r[6]);
        CHECK(e > 0);
        if (exact.count(r[0])) CHECK(e == exact[r[0]]);
        exact[r[0]] = e;
        if (r[1] == "closed-form") {
            CHECK(std::stod(r[4]) == 0);
        } else {
            CHECK(std::stoi(r[2]) >= 1);
            CHECK(std::stod(r[4]) > 0);
            CHECK(std::stod(r[5]) > 0);
        }
    }
    CHECK(estimators.size() == 3);
    for (const auto& [configuration, names] : estimators) {
        INFO(configuration);
        CHECK(names == std::set<std::string>{"closed-form", "uniform", "stratified", "solid-angle"});
    }
    std::set<std::string> methods;
    for (std::size_t i = 1; i < interp.size(); ++i) {
        REQUIRE(interp[i].size() == 7);
        methods.insert(interp[i][0]);
        CHECK(std::stod(interp[i][5]) > 0);
    }
    CHECK(methods == std::set<std::string>{"nearest", "bilinear", "catmull-rom"});

    for (const char* name :
         {"run-photometry-area-convergence.png", "run-photometry-area-time.png", "run-photometry-interpolation.png"}) {
        INFO(name);
        int w = 0, h = 0;
        REQUIRE(isPng((dir / "plots" / name).string(), w, h));
        CHECK(w >= 760);
        CHECK(h >= 560);
    }

    // The short table on the terminal: nine estimator rows with a slope, three interpolation rows.
    const std::string text = [&] {
        std::ifstream in(out);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }();
    CHECK(text.find("photometry: area-light estimators against the closed form") != std::string::npos);
    CHECK(text.find("photometry: goniometric table interpolation against table step") != std::string::npos);
    int estimatorRows = 0, interpolationRows = 0;
    std::stringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        for (const char* e : {" uniform ", " stratified ", " solid-angle "})
            if (line.find(e) != std::string::npos && line.find("e-0") != std::string::npos) ++estimatorRows;
        for (const char* m : {"  nearest ", "  bilinear ", "  catmull-rom "})
            if (line.rfind(m, 0) == 0) ++interpolationRows;
    }
    CHECK(estimatorRows == 9);
    CHECK(interpolationRows == 3);
    std::filesystem::remove_all(dir);
}
#endif
