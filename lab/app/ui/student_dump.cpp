#include "app/ui/student_dump.hpp"

#include "app/ui/student_panel.hpp"
#include "lightlab/render.hpp"

namespace lightlab::lab {

namespace {
using Json = nlohmann::ordered_json;

#ifdef LIGHTLAB_HAVE_STUDENT
/// The comparison at a pin: the library's own JSON (comparisonJson), plus the first difference's
/// quantity and exercise on their own so a test need not parse labels.
Json comparisonAt(const AppContext& ctx, const Pin& pin) {
    Json j;
    j["pixel"] = Json::array({pin.px, pin.py});
    const auto c = ctx.student.compare(ctx.state.scene, pin);
    if (!c) {
        j["hit"] = false;
        return j;
    }
    j["hit"] = true;
    const Json full = Json::parse(student::comparisonJson(*c));
    if (c->firstDifference >= 0) {
        const auto& v = c->values[std::size_t(c->firstDifference)];
        j["first_difference"] = {{"index", c->firstDifference},
                                 {"label", v.label},
                                 {"quantity", v.quantity},
                                 {"exercise", v.exercise},
                                 {"light", v.lightIndex >= 0 ? Json(v.lightIndex) : Json(nullptr)}};
    } else {
        j["first_difference"] = nullptr;
    }
    j["issues"] = full["issues"];
    j["values"] = full["values"];
    return j;
}
#endif
}  // namespace

nlohmann::ordered_json studentDump(const AppContext& ctx) {
    const StudentSession& s = ctx.student;
    Json j;
    j["available"] = StudentSession::available();
    j["on"] = s.on();
    Json exercises = Json::array(), missing = Json::array();
    for (const auto& e : s.exercises()) {
        exercises.push_back({{"id", e.id}, {"title", e.title}, {"implemented", e.implemented}});
        if (!e.implemented) missing.push_back(e.id);
    }
    j["exercises"] = exercises;
    j["missing"] = missing;
    if (!s.on()) return j;
    const ManagedImage* main = ctx.images.find("main");
    j["main_impl"] = main ? Json(std::string(toString(main->image.impl()))) : Json(nullptr);
    // The banner's lines as drawn when expanded (the UI draws exactly these), and where things are.
    Json banner = Json::array();
    for (const auto& line : ui::studentBannerLines(ctx)) banner.push_back(line.text);
    j["banner"] = banner;
    j["banner_collapsed"] = s.bannerCollapsed;
    auto rect = [](const std::array<float, 4>& r) {
        return r[2] > 0 ? Json::array({r[0], r[1], r[2], r[3]}) : Json(nullptr);
    };
    j["banner_rect"] = rect(s.bannerRect);
    j["heat_map_rect"] = rect(s.heatRect);
    j["heat_term"] = std::string(toString(s.heatTerm));
    const StudentCheck& c = s.check();
    j["check"] = {{"ready", c.ready},
                  {"term", std::string(toString(c.term))},
                  {"size", Json::array({c.width, c.height})},
                  {"max_difference", c.maxDifference},
                  {"threshold", c.threshold},
                  {"differing_pixels", c.differingPixels},
                  {"non_finite_pixels", c.nonFinitePixels},
                  {"covered_pixels", c.coveredPixels},
                  {"issues", c.issues}};
#ifdef LIGHTLAB_HAVE_STUDENT
    if (const Pin* shown = ctx.inspected()) {
        Json ins = comparisonAt(ctx, *shown);
        ins["source"] = ctx.inspectingHover() ? "hover" : "pin";
        j["inspector"] = ins;
    } else {
        j["inspector"] = nullptr;
    }
    Json pins = Json::array();
    for (const Pin& p : ctx.state.pins) pins.push_back(comparisonAt(ctx, p));
    j["pins"] = pins;
#endif
    return j;
}

}  // namespace lightlab::lab
