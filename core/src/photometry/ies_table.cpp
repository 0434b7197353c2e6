// Symmetric IES data unfolded to the full range (LM-63-2002 section 5.10, horizontal angles).
#include "lightlab/photometry/ies_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "lightlab/errors.hpp"

namespace lightlab {

namespace {
bool near(double a, double b) { return std::abs(a - b) < 1e-6; }
}  // namespace

IesSymmetry symmetryOf(const IesFile& f) {
    const auto& h = f.horizontalDeg;
    if (f.photometricType != 1) return near(h.front(), 0) ? IesSymmetry::LateralAB : IesSymmetry::None;
    if (h.size() == 1) return IesSymmetry::Axial;
    if (near(h.front(), 90) && near(h.back(), 270)) return IesSymmetry::BilateralC90;
    if (near(h.back(), 90)) return IesSymmetry::Quadrant;
    if (near(h.back(), 180)) return IesSymmetry::BilateralC0;
    return IesSymmetry::None;  // 0–360, or 0–(360 − step) with the 360° entry left out
}

std::string describe(IesSymmetry s) {
    switch (s) {
        case IesSymmetry::Axial: return "axially symmetric (one C-plane)";
        case IesSymmetry::Quadrant: return "quadrant symmetric (C 0-90°)";
        case IesSymmetry::BilateralC0: return "bilaterally symmetric about the C0-C180 plane (C 0-180°)";
        case IesSymmetry::BilateralC90: return "bilaterally symmetric about the C90-C270 plane (C 90-270°)";
        case IesSymmetry::None: return "no symmetry (full range)";
        case IesSymmetry::LateralAB: return "laterally symmetric (H 0-90°, mirrored to -90-90°)";
    }
    return "";
}

GoniometricTable goniometricTableFromIes(const IesFile& f, double tiltDeg, TableInterpolation interpolation) {
    GoniometricTable t;
    t.interpolation = interpolation;
    t.system = f.photometricType == 1   ? PhotometricSystem::TypeC
               : f.photometricType == 2 ? PhotometricSystem::TypeB
                                        : PhotometricSystem::TypeA;
    t.thetaDeg = f.verticalDeg;
    const std::size_t nV = f.verticalDeg.size(), nH = f.horizontalDeg.size();
    const double scale = f.candelaScale() * f.tilt.factorAt(tiltDeg);
    auto row = [&](std::size_t h) {
        std::vector<double> r(nV);
        for (std::size_t v = 0; v < nV; ++v) r[v] = f.candela[h * nV + v] * scale;
        return r;
    };

    // Collect (angle, row) for every angle the symmetry implies, keyed by the angle.
    std::map<long long, std::pair<double, std::vector<double>>> rows;  // key: angle in micro-degrees
    auto add = [&](double angle, const std::vector<double>& r) {
        const long long key = std::llround(angle * 1e6);
        rows.emplace(key, std::make_pair(angle, r));  // the first one written wins (the file's own entry)
    };
    const IesSymmetry symmetry = symmetryOf(f);
    if (t.system == PhotometricSystem::TypeC) {
        if (symmetry == IesSymmetry::Axial) {
            t.phiDeg = {0.0};
            t.values = row(0);
            return t;
        }
        auto mod360 = [](double a) { return std::fmod(std::fmod(a, 360.0) + 360.0, 360.0); };
        for (std::size_t h = 0; h < nH; ++h) {
            const double c = f.horizontalDeg[h];
            const auto r = row(h);
            add(mod360(c), r);
            switch (symmetry) {
                case IesSymmetry::Quadrant:  // mirror about C0–C180 and C90–C270
                    add(mod360(180 - c), r);
                    add(mod360(180 + c), r);
                    add(mod360(360 - c), r);
                    break;
                case IesSymmetry::BilateralC0: add(mod360(360 - c), r); break;
                case IesSymmetry::BilateralC90: add(mod360(180 - c), r); break;
                default: break;
            }
        }
        // Now C covers [0, 360); close the period with C = 360° equal to C = 0°.
        if (rows.empty() || rows.begin()->first != 0)
            throw InputError(f.path, "horizontal angles", "the unfolded data have no C = 0° plane (internal error)");
        const auto zero = rows.begin()->second.second;
        // Light frame: φ = 360° − C, so walk C downward from 360° to 0°.
        t.phiDeg.push_back(0.0);
        t.values.insert(t.values.end(), zero.begin(), zero.end());
        for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
            if (it->first == 0) continue;
            t.phiDeg.push_back(360.0 - it->second.first);
            t.values.insert(t.values.end(), it->second.second.begin(), it->second.second.end());
        }
        t.phiDeg.push_back(360.0);
        t.values.insert(t.values.end(), zero.begin(), zero.end());
        return t;
    }
    // Types A and B: H stays as it is; 0–90 is mirrored to −90–0 (lateral symmetry).
    for (std::size_t h = 0; h < nH; ++h) {
        const auto r = row(h);
        add(f.horizontalDeg[h], r);
        if (symmetry == IesSymmetry::LateralAB) add(-f.horizontalDeg[h], r);
    }
    for (const auto& [key, entry] : rows) {
        t.phiDeg.push_back(entry.first == 0 ? 0.0 : entry.first);
        t.values.insert(t.values.end(), entry.second.begin(), entry.second.end());
    }
    return t;
}

}  // namespace lightlab
