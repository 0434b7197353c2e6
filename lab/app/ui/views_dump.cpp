#include "app/ui/views_dump.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/ui/photometry_view.hpp"
#include "app/views/cross_section.hpp"
#include "app/views/inset_view.hpp"
#include "app/views/inspection.hpp"
#include "app/views/light_plots.hpp"
#include "app/views/vector_field.hpp"

namespace lightlab::lab {

namespace {
using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json vec2(const glm::vec2& v) { return Json::array({v.x, v.y}); }

int shownLight(const AppContext& ctx) {
    const Scene& scene = ctx.state.scene;
    return scene.lights.empty() ? -1 : std::clamp(ctx.state.selectedLight, 0, int(scene.lights.size()) - 1);
}

Json fieldJson(const AppContext& ctx) {
    const ViewOverlays& ov = ctx.overlays;
    Json j = {{"on", ov.vectorField}, {"arrows_drawn", ov.fieldArrowsDrawn}};
    if (!ov.vectorField) return j;
    const VectorField f = sampleVectorField(ctx.state.scene, shownLight(ctx), ov.fieldColumns, ov.fieldRows);
    j["light"] = f.light;
    j["columns"] = f.columns;
    j["rows"] = f.rows;
    j["h_spread_deg"] = largestHalfVectorSpreadDeg(f);
    Json pts = Json::array();
    for (const FieldPoint& p : f.points)
        pts.push_back({{"pixel", Json::array({p.px, p.py})},
                       {"x", vec(p.x)},
                       {"n", vec(p.n)},
                       {"e", vec(p.e)},
                       {"l", vec(p.l)},
                       {"r", vec(p.r)},
                       {"h", vec(p.h)},
                       {"front", p.front}});
    j["points"] = pts;
    return j;
}

Json insetJson(const AppContext& ctx, const std::optional<ShadeResult>& pinned) {
    const ViewOverlays& ov = ctx.overlays;
    const InsetView v = insetView(ctx.state.scene.camera, ov.insetYawDeg, ov.insetPitchDeg);
    Json j = {{"on", ov.inset},
              {"drawn", ov.insetDrawn},
              {"rect", Json::array({ov.insetMin.x, ov.insetMin.y, ov.insetMax.x, ov.insetMax.y})},
              {"yaw_deg", ov.insetYawDeg},
              {"pitch_deg", ov.insetPitchDeg},
              {"forward", vec(v.forward)},
              {"right", vec(v.right)},
              {"up", vec(v.up)}};
    if (!pinned) return j;
    auto p2 = [&](const Vec3& d) {
        const glm::dvec2 p = projectInset(v, d);
        return Json::array({p.x, p.y});
    };
    Json vs = {{"n", p2(pinned->n)}, {"e", p2(pinned->e)}};
    const int light = shownLight(ctx);
    if (light >= 0 && light < int(pinned->lights.size())) {
        const auto& t = pinned->lights[std::size_t(light)];
        vs["l"] = p2(t.l);
        vs["r"] = p2(t.r);
        vs["h"] = p2(t.h);
    }
    j["vectors"] = vs;
    return j;
}

Json lobeJson(const std::vector<LobeSample>& lobe) {
    Json j = Json::array();
    for (std::size_t k = 0; k < lobe.size(); k += 10)
        j.push_back(
            {{"angle_deg", lobe[k].angleDeg}, {"direction", vec(lobe[k].direction)}, {"specular", lobe[k].specular}});
    return j;
}

Json lobeComparisonJson(const AppContext& ctx) {
    const LabState& st = ctx.state;
    Json j = {{"on", ctx.overlays.lobeComparison}};
    const Pin* pin = st.selected();
    const auto point = pin ? surfacePointOf(st.scene, *pin) : std::nullopt;
    const int light = shownLight(ctx);
    if (!point || light < 0) return j;
    const ShadeResult r = shadeExplained(st.scene, *point);
    const auto& t = r.lights[std::size_t(light)];
    // The cross-section's plane, as the panel (and the dump's cross_section) takes it.
    const PlaneFrame frame = makePlaneFrame(r.x, r.n, st.plane == CrossSectionPlane::NormalEye ? r.e : t.l);
    const LobeComparison c = compareLobes(st.scene, *point, frame, st.lobeAllLights ? -1 : light, 91);
    j["p"] = c.p;
    j["q"] = c.q;
    j["phong"] = lobeJson(c.phong);
    j["blinn_phong"] = lobeJson(c.blinnPhong);
    return j;
}

Json spotJson(const AppContext& ctx, const std::optional<ShadeResult>& pinned) {
    const Scene& scene = ctx.state.scene;
    const SpotPlotDrawn& d = ctx.overlays.spotPlot;
    const int light = shownSpotLight(scene, ctx.state.selectedLight);
    if (light < 0) return nullptr;
    const SpotFalloff f = spotFalloff(scene, light, pinned ? &*pinned : nullptr, 181);
    Json samples = Json::array();
    for (std::size_t k = 0; k < f.samples.size(); k += 10)
        samples.push_back({{"alpha_deg", f.samples[k].alphaDeg}, {"factor", f.samples[k].factor}});
    return {{"light", f.light},
            {"exponent", f.exponent},
            {"cutoff_deg", f.cutoffDeg},
            {"alpha_max_deg", f.alphaMaxDeg},
            {"samples", samples},
            {"pin_alpha_deg", f.pinAlphaDeg ? Json(*f.pinAlphaDeg) : Json(nullptr)},
            {"pin_factor", f.pinFactor ? Json(*f.pinFactor) : Json(nullptr)},
            {"drawn",
             {{"light", d.light},
              {"rect", Json::array({d.min.x, d.min.y, d.max.x, d.max.y})},
              {"cutoff_x", d.cutoffX},
              {"pin_x", d.pinX},
              {"pin_marked", d.pinMarked}}}};
}

Json tableMarksJson(const AppContext& ctx) {
    const Scene& scene = ctx.state.scene;
    const int g = shownGoniometricLight(scene, ctx.state.selectedLight);
    if (g < 0) return nullptr;
    const auto& table = std::get<GoniometricLight>(scene.lights[std::size_t(g)].source).table;
    Json planes = Json::array();
    for (int i = 0; i < 2; ++i) {
        const double c = ctx.photometry.planeDeg + 90 * i;
        Json marks = Json::array();
        for (const TableMark& m : tableMarks(table, lightFramePhiOfCPlane(c)))
            marks.push_back(
                {{"angle_deg", m.angleDeg}, {"intensity", m.intensity}, {"on_table_plane", m.onTablePlane}});
        planes.push_back({{"c_plane_deg", c}, {"marks", marks}});
    }
    return {{"light", g}, {"drawn", ctx.overlays.tableMarksDrawn}, {"planes", planes}};
}
}  // namespace

nlohmann::ordered_json viewsDump(const AppContext& ctx) {
    const ViewOverlays& ov = ctx.overlays;
    const Pin* pin = ctx.state.selected();
    const auto pinned = pin ? inspectPin(ctx.state.scene, *pin) : std::nullopt;
    Json labels = Json::array();
    for (const DrawnLabel& l : ov.pinLabels)
        labels.push_back(
            {{"text", l.text}, {"tip", vec2(l.tip)}, {"rect", Json::array({l.min.x, l.min.y, l.max.x, l.max.y})}});
    Json j;
    j["arrow_scale"] = ov.arrowScale;
    j["pin_labels"] = labels;
    j["vector_field"] = fieldJson(ctx);
    j["inset"] = insetJson(ctx, pinned);
    j["lobe_comparison"] = lobeComparisonJson(ctx);
    j["spot_plot"] = spotJson(ctx, pinned);
    j["table_marks"] = tableMarksJson(ctx);
    const DrawingSizes& d = ov.drawing;
    j["drawing"] = {{"scale", d.scale},         {"arrow_width", d.arrowWidth},
                    {"arrowhead", d.arrowhead}, {"handle_radius", d.handleRadius},
                    {"pin_ring", d.pinRing},    {"label_px", d.labelPx},
                    {"keys_px", d.keysPx}};
    j["local_model_note"] = ov.localModelNote;
    j["local_model_note_folded"] = ov.localModelFolded;
    j["difference"] = {{"choice", differenceStageName(ov.difference)},
                       {"shown", differenceStageName(ov.differenceShown)},
                       {"max_diff", ctx.compareMaxDiff},
                       {"mean_diff", ctx.compareMeanDiff}};
    return j;
}

void viewsAction(AppContext& ctx, const nlohmann::json& j) {
    ViewOverlays& ov = ctx.overlays;
    auto flag = [&](const char* key, bool& target) {
        if (!j.contains(key)) return;
        if (!j[key].is_boolean()) throw std::invalid_argument(std::string("\"") + key + "\" must be true or false");
        target = j[key].get<bool>();
    };
    auto pair = [&](const char* key) {
        const auto& v = j[key];
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            throw std::invalid_argument(std::string("\"") + key + "\" must be [a, b]");
        return std::make_pair(v[0].get<double>(), v[1].get<double>());
    };
    flag("vector_field", ov.vectorField);
    flag("field_r", ov.fieldShowsR);
    flag("inset", ov.inset);
    flag("lobe_comparison", ov.lobeComparison);
    if (j.contains("field_grid")) {
        const auto [c, r] = pair("field_grid");
        if (c < 1 || c > 40 || r < 1 || r > 40) throw std::invalid_argument("\"field_grid\" must lie within 1…40");
        ov.fieldColumns = int(c);
        ov.fieldRows = int(r);
    }
    if (j.contains("arrow_scale")) {
        if (!j["arrow_scale"].is_number() || !(j["arrow_scale"].get<double>() >= 0.4) ||
            !(j["arrow_scale"].get<double>() <= 3))
            throw std::invalid_argument("\"arrow_scale\" must be a number within 0.4…3");
        ov.arrowScale = j["arrow_scale"].get<float>();
    }
    if (j.contains("inset_orbit")) {
        const auto [yaw, pitch] = pair("inset_orbit");
        ov.insetYawDeg = yaw;
        ov.insetPitchDeg = std::clamp(pitch, -85.0, 85.0);
    }
    if (j.contains("difference")) {
        const std::string d = j["difference"].is_string() ? j["difference"].get<std::string>() : "";
        if (d == "auto")
            ov.difference = DifferenceStage::Auto;
        else if (d == "displayed")
            ov.difference = DifferenceStage::Displayed;
        else if (d == "linear")
            ov.difference = DifferenceStage::Linear;
        else
            throw std::invalid_argument("\"difference\" must be auto, displayed or linear");
    }
}

}  // namespace lightlab::lab
