#include "app/views/global_steps.hpp"

#include <cstdio>

namespace lightlab::lab {

namespace {
std::string fraction(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}
}  // namespace

std::vector<Step> globalSteps(const Scene& scene, const ShadeResult& local, const global::GlobalPixel& g,
                              const global::GlobalSettings& s, const Translator& tr) {
    std::vector<Step> steps;
    for (std::size_t j = 0; j < scene.lights.size() && j < g.visibility.size(); ++j) {
        const double v = g.visibility[j];
        const char* key = !s.shadows ? "step.visibility.off"
                          : v >= 1   ? "step.visibility.full"
                          : v <= 0   ? "step.visibility.none"
                                     : "step.visibility.part";
        steps.push_back({"visibility",
                         int(j),
                         VectorTag::L,
                         {TermTag::Diffuse, TermTag::Specular},
                         format(tr(key), {scene.lights[j].name, fraction(v)})});
    }
    steps.push_back(
        {"indirect",
         -1,
         VectorTag::None,
         {TermTag::Ambient},
         format(tr(s.bounces == 0 ? "step.indirect.off" : "step.indirect"),
                {rgbText(g.indirect), rgbText(g.indirectStdError), std::to_string(g.samples), rgbText(g.ambient)})});
    steps.push_back({"global_sum",
                     -1,
                     VectorTag::None,
                     {TermTag::Sum},
                     format(tr(s.ambient ? "step.global_sum.ambient" : "step.global_sum"),
                            {rgbText(s.shadows ? g.directShadowed : g.direct), rgbText(g.indirect), rgbText(g.total),
                             rgbText(local.total), rgbText(g.ambient)})});
    return steps;
}

}  // namespace lightlab::lab
