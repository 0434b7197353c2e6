// lightlab_photometry_report [--quick] [--out DIR]: the measurements behind docs/photometry.md —
// interpolation error against table step, area-light estimators against the closed form (per
// sample count and per time), the real IES files' integrated flux. Writes CSV + PNG into DIR
// (default: docs/images of the source tree). A measurement tool, not a test: it judges nothing.
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

#include "studies.hpp"

int main(int argc, char** argv) {
    lightlab::report::Options options;
    options.outDir = std::string(LIGHTLAB_SOURCE_DIR) + "/docs/images";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--quick"))
            options.quick = true;
        else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
            options.outDir = argv[++i];
        else {
            std::fprintf(stderr, "usage: %s [--quick] [--out DIR]\n", argv[0]);
            return 2;
        }
    }
    try {
        std::filesystem::create_directories(options.outDir);
        lightlab::report::interpolationStudy(options);
        lightlab::report::areaStudy(options);
        lightlab::report::iesFluxStudy(options);
        lightlab::report::polarStudy(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
