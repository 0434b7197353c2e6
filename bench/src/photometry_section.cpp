#include "photometry_section.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "studies.hpp"

namespace lightlab::bench {

namespace {

/// FILE.ext → FILE-photometry- (the prefix of this section's files beside it).
std::string prefixBeside(const std::string& file) {
    const std::filesystem::path p(file);
    return (p.parent_path() / (p.stem().string() + "-photometry-")).string();
}

std::string sci(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2e", v);
    return buf;
}

std::string fixed2(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+.2f", v);
    return buf;
}

}  // namespace

struct PhotometrySection {
    report::AreaStudy area;
    report::InterpolationStudy interp;
};

std::shared_ptr<const PhotometrySection> measurePhotometrySection(const PhotometrySectionOptions& o) {
    report::Options ro;
    ro.quick = o.quick;
    ro.smoke = o.smoke;
    ro.csvPrefix = prefixBeside(o.csv);
    ro.pngPrefix = prefixBeside(o.plot);
    ro.verbose = false;
    for (const std::string& prefix : {ro.csvPrefix, ro.pngPrefix}) {
        const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
        if (!dir.empty()) std::filesystem::create_directories(dir);
    }
    auto s = std::make_shared<PhotometrySection>();
    s->area = report::areaStudy(ro);
    s->interp = report::interpolationStudy(ro);
    return s;
}

void printPhotometrySection(const PhotometrySection& s, std::ostream& out) {
    const report::AreaStudy& area = s.area;
    const report::InterpolationStudy& interp = s.interp;

    // Area lights: error at N = 16 and at the largest N, and the measured slope from N = 16 on.
    // Independent samples converge as N^-1/2; jittered strata of a smooth integrand as about N^-1
    // (docs/photometry.md, "Measured convergence").
    struct Curve {
        std::vector<double> n, error;
        double closedNs = 0;
    };
    std::map<std::pair<std::string, std::string>, Curve> curves;
    std::vector<std::pair<std::string, std::string>> order;
    std::vector<std::pair<std::string, double>> closedNs;  // in the studies' order
    for (const auto& r : area.rows) {
        if (r.estimator == "closed-form") {
            closedNs.emplace_back(r.configuration, r.nsPerEstimate);
            continue;
        }
        const auto key = std::make_pair(r.configuration, r.estimator);
        if (!curves.count(key)) order.push_back(key);
        curves[key].n.push_back(r.samples);
        curves[key].error.push_back(r.rmsRelativeError);
    }
    out << "\nphotometry: area-light estimators against the closed form (relative RMS error; slope of log error\n"
           "against log N from N = 16 on; expected -0.5 for independent samples, about -1 for strata)\n";
    char line[200];
    std::snprintf(line, sizeof line, "  %-14s %-12s %10s %10s %9s %8s\n", "configuration", "estimator", "N = 16",
                  "largest N", "N", "slope");
    out << line;
    for (const auto& key : order) {
        const Curve& c = curves[key];
        double at16 = 0;
        for (std::size_t i = 0; i < c.n.size(); ++i)
            if (c.n[i] == 16) at16 = c.error[i];
        const double slope = report::logLogSlope(c.n, c.error, 16, 1e9);
        std::snprintf(line, sizeof line, "  %-14s %-12s %10s %10s %9d %8s\n", key.first.c_str(), key.second.c_str(),
                      sci(at16).c_str(), sci(c.error.back()).c_str(), int(c.n.back()), fixed2(slope).c_str());
        out << line;
    }
    for (const auto& [name, ns] : closedNs) {
        std::snprintf(line, sizeof line, "  %-14s closed form: exact, %.0f ns per evaluation\n", name.c_str(), ns);
        out << line;
    }

    // Interpolation: error at 10° and 1° steps and the measured order between 10° and 1°.
    out << "photometry: goniometric table interpolation against table step (relative RMS error on a smooth\n"
           "analytic I; order = slope of log error against log step from 10° to 1°, expected 1, 2, 3)\n";
    std::snprintf(line, sizeof line, "  %-12s %10s %10s %10s %8s\n", "interpolation", "step 10°", "step 1°",
                  "step 0.5°", "order");
    out << line;
    std::map<std::string, Curve> byMethod;
    std::vector<std::string> methods;
    for (const auto& r : interp.rows) {
        if (!byMethod.count(r.interpolation)) methods.push_back(r.interpolation);
        byMethod[r.interpolation].n.push_back(r.stepDeg);
        byMethod[r.interpolation].error.push_back(r.relativeRmsError);
    }
    for (const auto& m : methods) {
        const Curve& c = byMethod[m];
        auto at = [&](double step) {
            for (std::size_t i = 0; i < c.n.size(); ++i)
                if (std::abs(c.n[i] - step) < 1e-9) return c.error[i];
            return 0.0;
        };
        std::snprintf(line, sizeof line, "  %-12s %10s %10s %10s %8s\n", m.c_str(), sci(at(10)).c_str(),
                      sci(at(1)).c_str(), sci(at(0.5)).c_str(),
                      fixed2(report::logLogSlope(c.n, c.error, 1, 10)).c_str());
        out << line;
    }
    out << "wrote";
    for (const auto* files : {&area.files, &interp.files})
        for (const std::string& f : *files) out << " " << f;
    out << "\n";
}

}  // namespace lightlab::bench
