// Polar diagrams of real IES files through core's polarSection (the data the lab draws): a visual
// check of the reader, the symmetry unfolding and the C-plane orientation.
#include <cstdio>

#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "lightlab/photometry/polar_plot.hpp"
#include "plot.hpp"
#include "studies.hpp"

namespace lightlab::report {

void polarStudy(const Options& options) {
    const std::string dir = std::string(LIGHTLAB_SOURCE_DIR) + "/data/ies/";
    const struct {
        const char* file;
        const char* title;
    } files[] = {
        {"erco_lightcast_downlight_defined_spot.ies", "ERCO Lightcast 30 deg spot"},
        {"ledalite_pendant_radiance_examp1.ies", "Ledalite pendant (direct/indirect)"},
        {"ael_asa_roadway_ASA_15M_R2.ies", "AEL ASA roadway, type II"},
        {"hew_bollard.ies", "H.E. Williams bollard"},
    };
    std::vector<PolarChart> charts;
    for (const auto& f : files) {
        const GoniometricTable t = goniometricTableFromIes(loadIes(dir + f.file));
        PolarChart chart{f.title, "cd", {}};
        // Light-frame φ = 360° − C: the C0–C180 section is φ = 0; the C90–C270 section is φ = 270 (C90 on the right).
        const struct {
            double phi;
            const char* label;
            Rgb color;
        } sections[] = {{0, "C0 (right) - C180", Rgb{200, 80, 40}}, {270, "C90 (right) - C270", Rgb{40, 110, 200}}};
        for (const auto& s : sections) {
            const PolarSection section = polarSection(t, s.phi, 720);
            PolarCurve curve{s.label, {}, {}, s.color};
            for (const auto& p : section.points) {
                curve.angleDeg.push_back(p.angleDeg);
                curve.value.push_back(p.intensity);
            }
            chart.curves.push_back(curve);
        }
        charts.push_back(chart);
    }
    writePolarPng(charts, 4, options.png("polar.png"));
    std::printf("polar diagrams: wrote photometry-polar.png\n");
}

}  // namespace lightlab::report
