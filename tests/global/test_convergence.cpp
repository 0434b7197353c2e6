// Monte Carlo convergence (E39): the RMS error of the estimate against the closed form falls as
// N^(-1/2) with N paths per pixel. Measured on the white furnace with Russian roulette from the first
// bounce (E38, E40), whose exact value L_e / (1 − ρ) is known, so the reference is not the code's own.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "global_test_scenes.hpp"
#include "lightlab/global/progressive_render.hpp"

using namespace lightlab;

namespace {
double rmsErrorAgainst(const std::vector<Color>& image, double expected) {
    double sum = 0;
    for (const Color& c : image) sum += (c.r - expected) * (c.r - expected);
    return std::sqrt(sum / double(image.size()));
}
/// The least-squares slope of log(error) against log(N).
double logLogSlope(const std::vector<double>& n, const std::vector<double>& error) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n.size(); ++i) mx += std::log(n[i]), my += std::log(error[i]);
    mx /= double(n.size());
    my /= double(n.size());
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
        sxy += (std::log(n[i]) - mx) * (std::log(error[i]) - my);
        sxx += (std::log(n[i]) - mx) * (std::log(n[i]) - mx);
    }
    return sxy / sxx;
}
}  // namespace

TEST_CASE("convergence: the furnace's RMS error falls with slope -1/2 on log-log (tolerance 0.1)") {
    const double rho = 0.6;
    std::vector<double> samples, errors;
    for (int n : {4, 16, 64, 256, 1024}) {
        Scene scene = global_testing::furnaceBox(rho, 1.0, global::kUnlimitedBounces, 16);
        scene.global->rouletteAfter = 0;
        scene.global->samples = n;
        scene.global->seed = std::uint64_t(n);  // independent runs for each N
        global::ProgressiveRender render(scene, *scene.global);
        render.addPasses(1);
        samples.push_back(n);
        errors.push_back(rmsErrorAgainst(render.mean(), 1.0 / (1 - rho)));
    }
    const double slope = logLogSlope(samples, errors);
    INFO("RMS errors " << errors[0] << " ... " << errors.back() << ", slope " << slope);
    // 256 pixels per N: the RMS error of each point is itself known to about 1/sqrt(2 * 256) ≈ 4.4%,
    // so the fitted slope over a factor 256 in N scatters by about 0.02; 0.1 leaves room and still
    // rejects -1 (a biased or correlated estimator) and 0 (no convergence).
    REQUIRE(slope == Approx(-0.5).margin(0.1));
}

TEST_CASE("convergence: the reported standard error matches the actual error (E39)") {
    const double rho = 0.6;
    Scene scene = global_testing::furnaceBox(rho, 1.0, global::kUnlimitedBounces, 16);
    scene.global->rouletteAfter = 0;
    scene.global->samples = 64;
    global::ProgressiveRender render(scene, *scene.global);
    render.addPasses(1);
    const auto se = render.standardError();
    double meanSe2 = 0;
    for (const Color& c : se) meanSe2 += c.r * c.r;
    meanSe2 /= double(se.size());
    const double rms = rmsErrorAgainst(render.mean(), 1.0 / (1 - rho));
    // For an unbiased estimator the mean squared error is the mean variance of the mean.
    REQUIRE(rms == Approx(std::sqrt(meanSe2)).epsilon(0.2));
}
