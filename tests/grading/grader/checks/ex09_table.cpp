// ex09 Goniometric table: bilinear interpolation in θ and φ, 0 outside the θ range.
// Reference: core's GoniometricTable::sample with TableInterpolation::Bilinear (lights/goniometric_table.hpp).
#include <algorithm>
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lights/goniometric_table.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    std::vector<double> thetas, phis, values;
    double theta = 0, phi = 0;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        const int nTheta = u.integer(), nPhi = u.integer();
        for (int i = 0; i < nTheta; ++i) thetas.push_back(u.scalar());
        for (int i = 0; i < nPhi; ++i) phis.push_back(u.scalar());
        for (int i = 0; i < nTheta * nPhi; ++i) values.push_back(u.scalar());
        theta = u.scalar();
        phi = u.scalar();
    }
    lightlab::GoniometricTable table(lightlab::TableInterpolation interpolation) const {
        lightlab::GoniometricTable t;
        t.thetaDeg = thetas;
        t.phiDeg = phis;
        t.values = values;
        t.interpolation = interpolation;
        return t;
    }
    double at(std::size_t iPhi, std::size_t iTheta) const { return values[iPhi * thetas.size() + iTheta]; }
};

/// Index of the interval holding v and the fraction in it (the last interval for v at the end).
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double v) {
    std::size_t i = 0;
    while (i + 2 < axis.size() && v >= axis[i + 1]) ++i;
    return {i, std::clamp((v - axis[i]) / (axis[i + 1] - axis[i]), 0.0, 1.0)};
}

class TableChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex09"; }
    std::string generalHint() const override {
        return "find the θ interval (and the φ interval when there is more than one φ), then interpolate linearly in "
               "θ and in φ; 0 outside the θ range";
    }

    std::vector<Case> edgeCases() const override {
        const std::vector<double> thetas{0, 30, 60, 90}, onePhi{0}, falloff{1, 0.8, 0.5, 0.4};
        const std::vector<double> t3{0, 45, 90}, phi5{0, 90, 180, 270, 360};
        // φ-major: five columns of three θ entries; the column at 360 repeats the one at 0.
        const std::vector<double> grid{1.0, 0.6, 0.2, 2.0, 1.2, 0.4, 0.5, 0.5, 0.5, 3.0, 1.0, 0.0, 1.0, 0.6, 0.2};
        return {
            cases::table("θ exactly on an entry (one φ: symmetric lamp)", thetas, onePhi, falloff, 30, 0,
                         "on an entry the result is that entry"),
            cases::table("θ between two entries", thetas, onePhi, falloff, 45, 0,
                         "halfway between 0.8 and 0.5 is 0.65"),
            cases::table("θ at the last entry", thetas, onePhi, falloff, 90, 0, "θ = θ_last is inside the table"),
            cases::table("θ beyond the table's range", thetas, onePhi, falloff, 100, 0,
                         "outside [θ_first, θ_last] the lamp emits nothing: return 0 (do not clamp to the last entry)"),
            cases::table("unevenly spaced θ", {0, 10, 50, 90}, onePhi, {2, 1.5, 0.5, 0.1}, 30, 0),
            cases::table("bilinear in θ and φ", t3, phi5, grid, 30, 135,
                         "interpolate in θ within two φ columns, then between the columns"),
            cases::table("φ = 360 is φ = 0", t3, phi5, grid, 60, 360),
            cases::table("φ in the last interval (270° to 360°)", t3, phi5, grid, 10, 300),
            cases::table("θ range starting above 0: θ below it", {20, 40, 80}, onePhi, {1, 2, 3}, 10, 0,
                         "below θ_first the lamp emits nothing: return 0"),
            // The table's boundaries: its first and last θ entries (inside), just beyond the last,
            // the last θ entry and φ = 360 together (the far corner), φ on an inner column, and a
            // table of a single θ interval.
            cases::table("θ at the first entry, range starting above 0", {20, 40, 80}, onePhi, {1, 2, 3}, 20, 0,
                         "θ = θ_first is inside the table: its entry"),
            cases::table("θ just beyond the last entry (90.01°)", thetas, onePhi, falloff, 90.01, 0,
                         "beyond θ_last the lamp emits nothing, however close"),
            cases::table("the far corner: θ at the last entry and φ = 360", t3, phi5, grid, 90, 360,
                         "θ = θ_last and φ = 360 are both inside the table: T(last φ, last θ)"),
            cases::table("θ at the last entry between φ columns", t3, phi5, grid, 90, 225,
                         "θ = θ_last is inside the table, also between φ columns"),
            cases::table("φ exactly on an inner column (270°)", t3, phi5, grid, 30, 270),
            cases::table("a single θ interval", {0, 60}, onePhi, {2, 1}, 45, 0, "a quarter of the way from 1 to 2"),
        };
    }

    Case randomCase(Random& random) const override {
        // A random table: 2..7 θ entries (at least 1° apart) and 1 or 3..6 φ columns over [0, 360].
        const int nTheta = random.integer(2, 7);
        std::vector<double> thetas;
        const double first = random.chance(0.5) ? 0.0 : std::floor(random.uniform(0, 40));
        const double last = std::min(180.0, first + std::floor(random.uniform(30, 140)));
        thetas.push_back(first);
        for (int i = 1; i < nTheta - 1; ++i) thetas.push_back(0);
        thetas.push_back(last);
        for (int i = 1; i < nTheta - 1; ++i)
            thetas[std::size_t(i)] = first + (last - first) * (i + random.uniform(-0.3, 0.3)) / (nTheta - 1);
        for (double& t : thetas) t = std::round(t * 4) / 4;  // quarter degrees: exact in float
        std::sort(thetas.begin(), thetas.end());
        thetas.erase(std::unique(thetas.begin(), thetas.end()), thetas.end());
        if (thetas.size() < 2) thetas = {first, first + 10};
        std::vector<double> phis{0};
        if (random.chance(0.6)) {
            const int nPhi = random.integer(3, 6);
            phis.clear();
            for (int i = 0; i < nPhi; ++i) phis.push_back(360.0 * i / (nPhi - 1));
            for (std::size_t i = 1; i + 1 < phis.size(); ++i) phis[i] = std::round(phis[i] + random.uniform(-20, 20));
        }
        std::vector<double> values(thetas.size() * phis.size());
        for (double& v : values) v = std::round(random.uniform(0, 5) * 64) / 64;
        if (phis.size() > 1)
            for (std::size_t i = 0; i < thetas.size(); ++i) values[(phis.size() - 1) * thetas.size() + i] = values[i];
        double theta;
        for (;;) {
            theta = f32(random.uniform(std::max(0.0, thetas.front() - 15), std::min(180.0, thetas.back() + 15)));
            // Not within a thousandth of a degree outside the ends (core allows 1e-9 there, a float cannot).
            if (std::abs(theta - thetas.front()) > 1e-3 && std::abs(theta - thetas.back()) > 1e-3) break;
        }
        return cases::table("random", thetas, phis, values, theta, random.uniform(0, 360));
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const double expected = in.table(lightlab::TableInterpolation::Bilinear).sample(in.theta, in.phi);
        const double maxValue = *std::max_element(in.values.begin(), in.values.end());
        return compareOutputs(
            {expected}, {floatTolerance(expected, maxValue)}, got,
            [&] {
                const bool inside = in.theta >= in.thetas.front() && in.theta <= in.thetas.back();
                const double clampedTheta = std::clamp(in.theta, in.thetas.front(), in.thetas.back());
                const auto [it, ft] = locate(in.thetas, clampedTheta);
                std::size_t ip = 0, ipNext = 0;
                double fp = 0;
                if (in.phis.size() > 1) {
                    const auto located = locate(in.phis, in.phi);
                    ip = located.first;
                    fp = located.second;
                    ipNext = ip + 1;
                }
                const double lowPhi = (1 - ft) * in.at(ip, it) + ft * in.at(ip, it + 1);
                const double highPhi = (1 - ft) * in.at(ipNext, it) + ft * in.at(ipNext, it + 1);
                const double bilinearClamped = (1 - fp) * lowPhi + fp * highPhi;
                std::vector<Misconception> m;
                if (in.theta == in.thetas.front() || in.theta == in.thetas.back())
                    m.push_back(
                        {"θ_first and θ_last belong to the table: a θ exactly at an end is inside (outside "
                         "means θ < θ_first or θ > θ_last)",
                         {0.0}});
                m.push_back(
                    {"you returned the nearest entry: interpolate linearly in θ and in φ",
                     {inside ? in.table(lightlab::TableInterpolation::Nearest).sample(in.theta, in.phi) : 0.0}});
                m.push_back({"you interpolated in θ only: with several φ columns interpolate between them too",
                             {inside ? lowPhi : 0.0}});
                m.push_back(
                    {"outside [θ_first, θ_last] the lamp emits nothing: return 0 instead of the nearest end value",
                     {bilinearClamped}});
                m.push_back({"you took the entry below instead of interpolating: blend it with the next one",
                             {inside ? in.at(fp < 1 ? ip : ipNext, ft < 1 ? it : it + 1) : 0.0}});
                if (in.phis.size() > 1 && inside) {
                    // Storage read θ-major (values[iTheta * nPhi + iPhi]) instead of φ-major.
                    auto swapped = [&](std::size_t iPhi, std::size_t iTheta) {
                        return in.values[iTheta * in.phis.size() + iPhi];
                    };
                    const double low = (1 - ft) * swapped(ip, it) + ft * swapped(ip, it + 1);
                    const double high = (1 - ft) * swapped(ipNext, it) + ft * swapped(ipNext, it + 1);
                    m.push_back(
                        {"values are stored φ-major: T(j, i) = values[j * thetaDeg.size() + i] (use table.at(j, i))",
                         {(1 - fp) * low + fp * high}});
                    m.push_back({"you swapped the two fractions: s belongs to θ, t to φ",
                                 {(1 - ft) * ((1 - fp) * in.at(ip, it) + fp * in.at(ip, it + 1)) +
                                  ft * ((1 - fp) * in.at(ipNext, it) + fp * in.at(ipNext, it + 1))}});
                }
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        std::string s = "θ = " + formatScalar(in.theta) + "°, φ = " + formatScalar(in.phi) + "°; table thetaDeg = [";
        for (std::size_t i = 0; i < in.thetas.size(); ++i) s += (i ? ", " : "") + formatScalar(in.thetas[i]);
        s += "], phiDeg = [";
        for (std::size_t i = 0; i < in.phis.size(); ++i) s += (i ? ", " : "") + formatScalar(in.phis[i]);
        s += "], values (one row per φ) = [";
        for (std::size_t j = 0; j < in.phis.size(); ++j) {
            s += j ? "; " : "";
            for (std::size_t i = 0; i < in.thetas.size(); ++i) s += (i ? ", " : "") + formatScalar(in.at(j, i));
        }
        return s + "]";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeTableChecks() { return std::make_unique<TableChecks>(); }

}  // namespace lightlab::grading
