// The white furnace (E40): inside a closed box of albedo ρ whose walls emit L_e, radiance is
// L_e (1 + ρ + ρ² + …) = L_e / (1 − ρ); with at most k bounces it is L_e (1 − ρ^(k+1)) / (1 − ρ).
#include <catch2/catch.hpp>

#include <cmath>

#include "global_test_scenes.hpp"
#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/global/progressive_render.hpp"

using namespace lightlab;
using global_testing::furnaceBox;

TEST_CASE("furnace: k bounces give the partial geometric sum exactly (no roulette, every path the same)") {
    for (double rho : {0.3, 0.5, 0.8}) {
        for (int k : {0, 1, 2, 3}) {
            const Scene scene = furnaceBox(rho, 2.0, k);
            global::ProgressiveRender render(scene, *scene.global);
            render.addPasses(2);
            const double expected = 2.0 * (1 - std::pow(rho, k + 1)) / (1 - rho);
            for (const Color& c : render.mean()) {
                REQUIRE(c.r == Approx(expected).epsilon(1e-12));
                REQUIRE(c.g == Approx(expected).epsilon(1e-12));
                REQUIRE(c.b == Approx(expected).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("furnace: unlimited bounces with Russian roulette converge to L_e / (1 - rho)") {
    for (double rho : {0.5, 0.8}) {
        Scene scene = furnaceBox(rho, 1.0, global::kUnlimitedBounces, 6);
        scene.global->rouletteAfter = 1;  // roulette from the second bounce on: the estimate has variance
        scene.global->samples = 64;
        global::ProgressiveRender render(scene, *scene.global);
        render.addPasses(8);
        const double expected = 1.0 / (1 - rho);
        const auto se = render.standardError();
        double sum = 0, sumSe2 = 0;
        for (std::size_t i = 0; i < se.size(); ++i) {
            REQUIRE(se[i].r > 0);  // roulette makes the paths differ
            sum += render.mean()[i].r;
            sumSe2 += se[i].r * se[i].r;
        }
        const double n = double(se.size());
        const double mean = sum / n, seOfMean = std::sqrt(sumSe2) / n;  // pixels are independent
        INFO("rho " << rho << ": mean " << mean << " +- " << seOfMean << ", expected " << expected);
        REQUIRE(std::abs(mean - expected) < 4 * seOfMean);
        REQUIRE(std::abs(mean - expected) < 0.01 * expected);
    }
}

TEST_CASE("furnace: a pixel's estimate reports the same closed form and its standard error") {
    Scene scene = furnaceBox(0.5, 1.0, global::kUnlimitedBounces, 4);
    scene.global->rouletteAfter = 0;
    const global::GlobalPixel p = global::estimatePixel(scene, *scene.global, 1, 2, 20000);
    REQUIRE(p.hit);
    REQUIRE(p.samples == 20000);
    // Seen from the camera: L_e + indirect, the indirect part ρ L_e / (1 − ρ) = 1.
    REQUIRE(p.emission.r == 1.0);
    REQUIRE(p.indirectStdError.r > 0);
    REQUIRE(std::abs(p.indirect.r - 1.0) < 4 * p.indirectStdError.r);
    REQUIRE(std::abs(p.total.r - 2.0) < 4 * p.totalStdError.r);
}
