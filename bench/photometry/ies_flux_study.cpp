// The integrated luminous flux of the real IES files by each interpolation (a CSV for docs/photometry.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lightlab/errors.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "studies.hpp"

namespace lightlab::report {

void iesFluxStudy(const Options& options) {
    const std::string dir = std::string(LIGHTLAB_SOURCE_DIR) + "/data/ies";
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".ies") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    const std::string csvPath = options.csv("ies-flux.csv");
    std::ofstream csv(csvPath);
    csv << "file,edition,type,symmetry,declared_lamp_lumens,flux_nearest,flux_bilinear,flux_catmull_rom,result\n";
    std::printf("IES files: integrated flux (lm) by interpolation\n");
    for (const auto& path : files) {
        const std::string name = path.filename().string();
        try {
            const IesFile f = loadIes(path.string());
            double flux[3];
            int k = 0;
            for (auto i : {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom})
                flux[k++] = luminousFlux(goniometricTableFromIes(f, 0, i));
            csv << name << "," << toString(f.edition) << "," << f.photometricType << ",\"" << describe(symmetryOf(f))
                << "\"," << f.declaredLampLumens() << "," << flux[0] << "," << flux[1] << "," << flux[2] << ",ok\n";
            std::printf("  %-50s %9.1f %9.1f %9.1f  declared %g\n", name.c_str(), flux[0], flux[1], flux[2],
                        f.declaredLampLumens());
        } catch (const InputError& e) {
            csv << name << ",,,,,,,,\"rejected: " << e.what() << "\"\n";
            std::printf("  %-50s rejected: %s\n", name.c_str(), e.what());
        }
    }
    std::printf("  wrote %s\n", csvPath.c_str());
}

}  // namespace lightlab::report
