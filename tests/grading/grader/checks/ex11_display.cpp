// ex11 Hue-preserving display: negatives to 0, then divide by the largest channel when it exceeds 1.
// Reference: core's applyDisplay(DisplayMode::PreserveHue, c) (display.hpp).
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "all_checks.hpp"
#include "lightlab/display.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

dvec3 input(const Case& c) {
    Unpack u(c.in);
    return u.vec3();
}

class DisplayChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex11"; }
    std::string generalHint() const override {
        return "c = max(c, 0) per channel; m = the largest channel; return c / m if m > 1, else c";
    }

    std::vector<Case> edgeCases() const override {
        return {
            cases::display("inside [0, 1]: unchanged", {0.2, 0.5, 0.8}, "a colour inside [0, 1] is returned unchanged"),
            cases::display("orange too bright: (2, 1, 0) becomes (1, 0.5, 0)", {2, 1, 0},
                           "divide every channel by the largest one: the ratios (the hue) stay"),
            cases::display("a negative channel", {1.5, -0.5, 0.75}, "negative channels become 0 first"),
            cases::display("largest channel exactly 1", {1, 0.5, 0.25}),
            cases::display("all channels negative", {-0.3, -1, -0.1}, "negative channels become 0"),
            cases::display("dark colour: not brightened", {0.1, 0.05, 0},
                           "only a colour whose largest channel exceeds 1 is scaled"),
            cases::display("very bright white", {10, 10, 10}),
            cases::display("negative and dark", {-0.2, 0.3, 0.6}),
            // The boundaries of both clamps: the largest channel exactly 1 next to a negative one,
            // a channel exactly 0, black, and two equal largest channels.
            cases::display("largest exactly 1 beside a negative channel", {-0.5, 1, 0.5},
                           "largest channel 1: not scaled; the negative channel becomes 0"),
            cases::display("a channel exactly 0, too bright", {0, 4, 2}, "(0, 4, 2) becomes (0, 1, 0.5)"),
            cases::display("black", {0, 0, 0}, "black stays black (nothing to divide)"),
            cases::display("two equal largest channels", {3, 3, 1.5}, "(3, 3, 1.5) becomes (1, 1, 0.5)"),
        };
    }

    Case randomCase(Random& random) const override {
        for (;;) {
            const dvec3 c = random.color(-0.5, 3);
            // Away from the switch at exactly 1, where float rounding of an input might decide it.
            if (std::abs(std::max({c.x, c.y, c.z}) - 1) < 1e-5) continue;
            return cases::display("random", c);
        }
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const dvec3 in = input(c);
        const lightlab::Color shown =
            lightlab::applyDisplay(lightlab::DisplayMode::PreserveHue, lightlab::Color(in.x, in.y, in.z));
        const dvec3 expected(shown.r, shown.g, shown.b);
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], 1));
        return compareOutputs(
            exp, tol, got,
            [&] {
                const dvec3 positive = glm::max(in, dvec3(0));
                const double largest = std::max({positive.x, positive.y, positive.z});
                const double largestRaw = std::max({in.x, in.y, in.z});
                std::vector<Misconception> m;
                auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
                add("clamping each channel changes the hue (the seed's 'Abhilfe: Clamping'): divide all channels by "
                    "the "
                    "largest one instead",
                    glm::clamp(in, dvec3(0), dvec3(1)));
                add("only scale when the largest channel exceeds 1: darker colours stay as they are",
                    largest > 0 ? positive / largest : positive);
                add("set negative channels to 0 first, then scale", largestRaw > 1 ? in / largestRaw : in);
                add("negative channels become 0 (max(c, 0) per channel)", largest > 1 ? in / largest : in);
                const double sum = positive.x + positive.y + positive.z;
                add("divide by the largest channel, not by the sum of the channels",
                    sum > 1 ? positive / sum : positive);
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override { return "c = " + formatVec(input(c)); }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeDisplayChecks() { return std::make_unique<DisplayChecks>(); }

}  // namespace lightlab::grading
