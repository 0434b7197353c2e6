#include "app/ui/state_dump.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "app/state/scene_session.hpp"
#include "app/ui/legibility_probe.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/student_dump.hpp"
#include "app/ui/value_rows.hpp"
#include "app/ui/views_dump.hpp"
#include "app/views/cross_section.hpp"
#include "app/views/formula.hpp"
#include "app/views/inspection.hpp"
#include "app/views/spectrum_view.hpp"

namespace lightlab::lab {

namespace {
using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

/// The inspector's rows as key → value ("lights[0].n_dot_l": 0.81, "n": [..], skip reasons as text).
Json rowsJson(const std::vector<ValueRow>& rows) {
    Json j = Json::object();
    for (const auto& r : rows) {
        if (r.kind == ValueRow::Kind::Heading || r.key.empty()) continue;
        if (r.kind == ValueRow::Kind::Text)
            j[r.key] = r.text;
        else if (r.values.size() == 1)
            j[r.key] = r.values[0];
        else
            j[r.key] = r.values;
    }
    return j;
}

Json pinJson(const AppContext& ctx, const Pin& pin) {
    const Scene& scene = ctx.state.scene;
    Json j;
    j["pixel"] = Json::array({pin.px, pin.py});
    j["hit"] = pin.hit.hit();
    if (!pin.hit.hit()) return j;
    j["object"] = scene.objects[std::size_t(pin.hit.object)].name;
    if (auto r = inspectPin(scene, pin)) j["values"] = rowsJson(valueRows(scene, pin, *r, ctx.tr));
    return j;
}

Json frameJson(const FrameStats& f) {
    Json j;
    j["last_ms"] = f.lastMs();
    j["average_ms"] = f.averageMs();
    std::vector<double> s = f.sessionMs;
    j["session_frames"] = s.size();
    if (!s.empty()) {
        std::sort(s.begin(), s.end());
        double sum = 0;
        for (double v : s) sum += v;
        j["session_mean_ms"] = sum / double(s.size());
        j["session_median_ms"] = s[s.size() / 2];
        j["session_p95_ms"] = s[std::min(s.size() - 1, s.size() * 95 / 100)];
        j["session_max_ms"] = s.back();
        j["session_ui_ms_per_frame"] = f.sessionUiMs / double(s.size());
        j["session_images_ms_per_frame"] = f.sessionImagesMs / double(s.size());
        j["session_draw_ms_per_frame"] = f.sessionDrawMs / double(s.size());
    }
    return j;
}

const char* mainViewName(MainView v) {
    switch (v) {
        case MainView::Scene3D: return "3d";
        case MainView::TermTable: return "table";
        case MainView::Compare: return "compare";
        case MainView::StudentDifference: return "student-difference";
    }
    return "3d";
}
}  // namespace

nlohmann::ordered_json stateDump(const AppContext& ctx) {
    const LabState& st = ctx.state;
    const Scene& scene = st.scene;
    const std::string lang(langCode(ctx.tr.lang()));
    Json j;
    j["lang"] = lang;
    j["preset"] = st.presetName.empty() ? Json(nullptr) : Json(st.presetName);
    j["preset_index"] = currentPresetIndex(ctx);
    j["scene_file"] = st.scenePath;
    j["title"] = scene.title.get(lang);
    j["description"] = scene.description.get(lang);
    j["variant"] = st.variant >= 0 ? Json(st.loaded.variants[std::size_t(st.variant)].name) : Json(nullptr);
    Json variants = Json::array();
    for (const auto& v : st.loaded.variants) variants.push_back(v.name);
    j["variants"] = variants;
    j["model"] = std::string(toString(scene.model));
    j["viewer"] = std::string(toString(scene.camera.viewer));
    j["display"] = std::string(toString(scene.display));
    j["false_colour"] = st.falseColour;
    j["presentation"] = st.presentation;
    j["main_view"] = mainViewName(ctx.mainView);
    j["scene_size"] = Json::array({scene.width, scene.height});
    j["camera"] = {{"position", vec(scene.camera.position)}, {"target", vec(scene.camera.target)}};

    Json view;
    view["image_rect"] =
        Json::array({ctx.view.image.min.x, ctx.view.image.min.y, ctx.view.image.size.x, ctx.view.image.size.y});
    view["render_size"] = Json::array({ctx.view.renderWidth, ctx.view.renderHeight});
    j["view"] = view;
    if (const ManagedImage* main = ctx.images.find("main")) {
        j["render"] = {{"impl", std::string(toString(main->image.impl()))},
                       {"refined", main->image.refined()},
                       {"preview_scale", main->image.previewScale()},
                       {"size", Json::array({main->image.width(), main->image.height()})},
                       {"shade_ns_per_pixel", main->image.shadeNanosecondsPerPixel()}};
    }
    j["frame"] = frameJson(ctx.frames);

    Json lights = Json::array();
    for (const Light& l : scene.lights) {
        Json lj;
        lj["name"] = l.name;
        lj["type"] = std::string(lightTypeName(l));
        lj["enabled"] = l.enabled;
        lj[isAtInfinity(l) ? "direction" : "position"] = vec(lightPositionOrDirection(l));
        lights.push_back(lj);
    }
    j["lights"] = lights;
    j["selected_light"] = st.selectedLight;

    Json pins = Json::array();
    for (const Pin& p : st.pins) pins.push_back(pinJson(ctx, p));
    j["pins"] = pins;
    j["selected_pin"] = st.selectedPin;
    if (const Pin* shown = ctx.inspected()) {
        Json ins = pinJson(ctx, *shown);
        ins["source"] = ctx.inspectingHover() ? "hover" : "pin";
        j["inspector"] = ins;
    } else {
        j["inspector"] = nullptr;
    }

    // The step-through, the formula with its highlight and the cross-section, all of the pixel the
    // panels show (AppContext::inspected()); each names it, so a test can see that they agree.
    const Pin* shown = ctx.inspected();
    const Json shownPixel = shown ? Json::array({shown->px, shown->py}) : Json(nullptr);
    const auto steps = ui::currentSteps(ctx);
    const Step* step = ui::currentStep(ctx, steps);
    Json sj;
    sj["index"] = step ? std::clamp(st.step, 0, int(steps.size()) - 1) : -1;
    sj["count"] = steps.size();
    Json all = Json::array();
    for (const auto& s : steps) {
        Json terms = Json::array();
        for (TermTag t : s.terms) terms.push_back(std::string(termName(t)));
        all.push_back({{"id", s.id},
                       {"light", s.light},
                       {"vector", std::string(vectorName(s.vector))},
                       {"terms", terms},
                       {"sentence", s.sentence}});
    }
    sj["current"] = step ? all[std::size_t(sj["index"].get<int>())] : Json(nullptr);
    sj["all"] = all;
    sj["pixel"] = shownPixel;
    j["steps"] = sj;
    if (const Pin* pin = shown) {
        if (auto r = inspectPin(scene, *pin)) {
            const Formula f = buildFormula(scene, scene.objects[std::size_t(pin->hit.object)].material, *r, ctx.tr);
            Json lit = Json::array();
            if (step)
                for (const auto& line : f.lines)
                    for (const auto& seg : line.segments)
                        if (isHighlighted(seg, *step)) lit.push_back(seg.text);
            j["formula"] = {{"text", f.text()}, {"highlighted", lit}, {"pixel", shownPixel}};

            // The cross-section at the selected pin: plane, angles and the lobe (every 10th sample).
            if (!scene.lights.empty()) {
                const int light = std::clamp(st.selectedLight, 0, int(scene.lights.size()) - 1);
                const auto& t = r->lights[std::size_t(light)];
                const PlaneFrame frame =
                    makePlaneFrame(r->x, r->n, st.plane == CrossSectionPlane::NormalEye ? r->e : t.l);
                const auto point = surfacePointOf(scene, *pin);
                const auto lobe = sampleLobe(scene, *point, frame, st.lobeAllLights ? -1 : light, 91);
                Json lj = Json::array();
                for (std::size_t k = 0; k < lobe.size(); k += 10)
                    lj.push_back({{"angle_deg", lobe[k].angleDeg},
                                  {"direction", vec(lobe[k].direction)},
                                  {"diffuse", lobe[k].diffuse},
                                  {"specular", lobe[k].specular}});
                auto point2 = [](const std::optional<ImVec2>& p) {
                    return p ? Json::array({p->x, p->y}) : Json(nullptr);
                };
                j["cross_section"] = {{"pixel", shownPixel},
                                      {"plane", st.plane == CrossSectionPlane::NormalEye ? "n-e" : "n-l"},
                                      {"origin", point2(ctx.crossOrigin)},
                                      {"light_handle", point2(ctx.crossLightHandle)},
                                      {"eye_handle", point2(ctx.crossEyeHandle)},
                                      {"light", light},
                                      {"u", vec(frame.u)},
                                      {"phi_deg", phiDegrees(*r, t)},
                                      {"theta_deg", thetaDegrees(*r, t)},
                                      {"lobe", lj}};
            }
        }
    }

    j["photometry"] = photometryDump(ctx);
    j["student"] = studentDump(ctx);
    j["views"] = viewsDump(ctx);
    j["spectrum"] = spectrumJson(spectrumView(scene, ctx.inspected()), ctx.spectrum);
    j["global"] = ui::globalDump(ctx);
    j["compare"] = {{"a", variantLabel(st, st.compare.a, ctx.tr)},
                    {"b", variantLabel(st, st.compare.b, ctx.tr)},
                    {"ready", ctx.compareReady},
                    {"max_diff", ctx.compareMaxDiff},
                    {"mean_diff", ctx.compareMeanDiff}};
    j["error"] = st.error.empty() ? Json(nullptr) : Json(st.error);
    j["status"] = st.status.empty() ? Json(nullptr) : Json(st.status);
    Json presets = Json::array();
    for (const auto& p : ctx.presets) presets.push_back(p.name);
    j["presets"] = presets;
    Json missing = Json::array();
    for (const auto& m : ctx.tr.missing()) missing.push_back(m);
    j["missing_translations"] = missing;
    // What the frame drew, measured from its draw lists (docs/lab.md#layout-and-legibility).
    j["legibility"] = ui::legibilityJson(ui::measureLegibility(ctx));
    return j;
}

void writeStateDump(const AppContext& ctx, const std::string& path) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write the state dump to " + path);
    out << stateDump(ctx).dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write the state dump to " + path);
}

}  // namespace lightlab::lab
