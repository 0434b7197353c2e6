#include "app/ui/photometry_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "app/i18n/labels.hpp"
#include "app/ui/app_context.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/value_rows.hpp"
#include "app/views/inspection.hpp"
#include "lightlab/photometry/area_irradiance.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_summary.hpp"
#include "lightlab/photometry/polar_plot.hpp"

namespace lightlab::lab {

namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json rgb(const Color& c) { return Json::array({c.r, c.g, c.b}); }
Json point2(const std::optional<ImVec2>& p) { return p ? Json::array({p->x, p->y}) : Json(nullptr); }

template <class T> int shownLightOf(const Scene& scene, int selected) {
    if (selected >= 0 && selected < int(scene.lights.size()) &&
        std::holds_alternative<T>(scene.lights[std::size_t(selected)].source))
        return selected;
    for (int i = 0; i < int(scene.lights.size()); ++i)
        if (std::holds_alternative<T>(scene.lights[std::size_t(i)].source)) return i;
    return -1;
}

const char* statusName(AreaSampleStatus s) {
    switch (s) {
        case AreaSampleStatus::Emits: return "emits";
        case AreaSampleStatus::BackOfLight: return "back_of_light";
        case AreaSampleStatus::MissedLight: return "missed_light";
    }
    return "?";
}

}  // namespace

double lightFramePhiOfCPlane(double c) {
    const double phi = std::fmod(360.0 - std::fmod(c, 360.0), 360.0);
    return phi < 0 ? phi + 360 : phi;
}

int shownGoniometricLight(const Scene& scene, int selected) { return shownLightOf<GoniometricLight>(scene, selected); }
int shownAreaLight(const Scene& scene, int selected) { return shownLightOf<AreaLight>(scene, selected); }

const FluxFacts& fluxFacts(PhotometryUi& ui, const Scene& scene, int index) {
    const auto& g = std::get<GoniometricLight>(scene.lights[std::size_t(index)].source);
    // The table can be edited (interpolation) or replaced (another file): key on what the flux depends on.
    const std::string key = g.sourceFile + "|" + std::string(toString(g.table.interpolation)) + "|" +
                            std::to_string(g.table.values.size()) + "|" + std::to_string(g.tiltDeg);
    if (key == ui.cacheKey) return ui.cached;
    FluxFacts f;
    f.file = g.iesPath.empty() ? g.sourceFile : g.iesPath;
    f.integratedLumens = luminousFlux(g.table);
    GoniometricTable bilinear = g.table;
    bilinear.interpolation = TableInterpolation::Bilinear;
    f.integratedBilinear = luminousFlux(bilinear);
    for (double v : g.table.values) f.peakCandela = std::max(f.peakCandela, v);
    if (!g.sourceFile.empty()) {
        try {
            const IesFile ies = loadIes(g.sourceFile);
            const IesFluxSummary s = summarizeFlux(ies);
            f.headline = iesHeadline(ies);
            f.declaredLumens = s.declaredLampLumens;
        } catch (const std::exception& e) {
            f.error = e.what();
        }
    }
    ui.cacheKey = key;
    ui.cached = f;
    return ui.cached;
}

bool setAreaShape(AreaLight& a, AreaShape shape) {
    if (a.shape == shape) return false;
    const double area = a.area();
    Vec3 t1, t2;
    a.tangents(t1, t2);  // cross(t1, t2) = the front normal
    const Vec3 n = a.normal();
    switch (shape) {
        case AreaShape::Rectangle: {
            const double side = std::sqrt(area);
            a.edgeU = t1 * side;
            a.edgeV = t2 * side;
            break;
        }
        case AreaShape::Disk:
            a.diskNormal = n;
            a.radius = std::sqrt(area / std::numbers::pi);
            break;
        case AreaShape::Polygon: {
            // A regular hexagon of circumradius R has the area (3√3 / 2) R².
            const double R = std::sqrt(area / (1.5 * std::sqrt(3.0)));
            a.polygonOffsets.clear();
            for (int k = 0; k < 6; ++k) {
                const double t = std::numbers::pi * k / 3;
                a.polygonOffsets.push_back((t1 * std::cos(t) + t2 * std::sin(t)) * R);
            }
            break;
        }
    }
    a.shape = shape;
    return true;
}

void scaleAreaLight(AreaLight& a, double factor) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    a.edgeU *= factor;
    a.edgeV *= factor;
    a.radius *= factor;
    for (Vec3& v : a.polygonOffsets) v *= factor;
}

std::optional<AreaSampleCheck> areaSampleCheck(const Scene& scene, int index, const SurfacePointT<double>& p,
                                               const Vec3& e) {
    const Light& light = scene.lights[std::size_t(index)];
    const auto* area = std::get_if<AreaLight>(&light.source);
    if (!area || !light.enabled) return std::nullopt;
    AreaSampleCheck c;
    c.light = index;
    c.estimator = samplingEstimatorOf(*area);
    c.samples = areaLightSamplePoints(*area, p.x);
    const Vec3 n = normalizeOr(p.n, Vec3(0, 0, 1));
    for (const auto& s : c.samples) {
        if (s.status == AreaSampleStatus::BackOfLight)
            ++c.backOfLight;
        else if (s.status == AreaSampleStatus::MissedLight)
            ++c.missed;
        else if (s.diffuseWeight(n) > 0)
            ++c.emitting;
        else
            ++c.belowHorizon;
    }
    // Core's diffuse term three ways: as the scene says, with the closed form, and from the samples
    // drawn (the same light with its sampling estimator). A copy of the scene, so nothing the user
    // edits changes.
    c.diffuseShown = shadeOneLight(scene, index, p.x, n, e, p.material).diffuse;
    Scene variant = scene;
    auto& a = std::get<AreaLight>(variant.lights[std::size_t(index)].source);
    a.diffuseEstimator = AreaEstimator::ClosedForm;
    c.diffuseClosed = shadeOneLight(variant, index, p.x, n, e, p.material).diffuse;
    a.diffuseEstimator = c.estimator;
    c.diffuseSampled = shadeOneLight(variant, index, p.x, n, e, p.material).diffuse;
    const double exact = luminance(c.diffuseClosed);
    c.relativeError = exact > 0 ? std::abs(luminance(c.diffuseSampled) - exact) / exact : 0.0;
    return c;
}

std::vector<AreaSampleCheck> areaSampleChecks(const Scene& scene, const Pin& pin) {
    std::vector<AreaSampleCheck> out;
    const auto p = surfacePointOf(scene, pin);
    if (!p) return out;
    const Vec3 e = eyeDirection(scene.camera, p->x);
    for (int j = 0; j < int(scene.lights.size()); ++j)
        if (auto c = areaSampleCheck(scene, j, *p, e)) out.push_back(std::move(*c));
    return out;
}

void appendAreaLightRows(std::vector<ValueRow>& rows, const Scene& scene, const Pin& pin, const ShadeResult& r, int j,
                         const Translator& tr) {
    const auto p = surfacePointOf(scene, pin);
    if (!p) return;
    const auto c = areaSampleCheck(scene, j, *p, r.e);
    if (!c) return;
    const std::string k = "lights[" + std::to_string(j) + "].";
    auto add = [&](const std::string& key, const char* label, ValueRow::Kind kind, std::vector<double> values,
                   const char* tip) {
        ValueRow v;
        v.key = k + key;
        v.label = tr(label);
        v.kind = kind;
        v.values = std::move(values);
        v.light = j;
        v.tooltip = tr(tip);
        rows.push_back(std::move(v));
    };
    add("diffuse_closed_form", "values.diffuse_closed_form", ValueRow::Kind::Colour,
        {c->diffuseClosed.r, c->diffuseClosed.g, c->diffuseClosed.b}, "tip.diffuse_closed_form");
    add("diffuse_sampled", "values.diffuse_sampled", ValueRow::Kind::Colour,
        {c->diffuseSampled.r, c->diffuseSampled.g, c->diffuseSampled.b}, "tip.diffuse_sampled");
    add("sampled_relative_error", "values.sampled_relative_error", ValueRow::Kind::Scalar, {c->relativeError},
        "tip.sampled_relative_error");
    ValueRow est;
    est.key = k + "sample_estimator";
    est.label = tr("values.sample_estimator");
    est.kind = ValueRow::Kind::Text;
    est.text = format(tr("values.sample_estimator_text"),
                      {lab::label(c->estimator, tr), std::to_string(c->samples.size()), std::to_string(c->emitting)});
    est.light = j;
    est.tooltip = tr("tip.sample_estimator");
    rows.push_back(std::move(est));
}

nlohmann::ordered_json photometryDump(const AppContext& ctx) {
    const Scene& scene = ctx.state.scene;
    const PhotometryUi& ui = ctx.photometry;
    Json j;
    j["tab_open"] = ctx.bottomTab == BottomTab::Light;
    j["plane_deg"] = ui.planeDeg;
    j["solid_in_view"] = ui.solidInView;
    j["solid_lines_in_view"] = ui.solidLinesDrawn;
    j["sample_points_in_view"] = ui.samplePointsDrawn;
    j["polar_origin"] = point2(ui.polarCentre);
    j["polar_radius_px"] = ui.polarRadius;
    j["solid_origin"] = point2(ui.solidCentre);

    const int g = shownGoniometricLight(scene, ctx.state.selectedLight);
    if (g >= 0) {
        const auto& light = std::get<GoniometricLight>(scene.lights[std::size_t(g)].source);
        Json gj;
        gj["light"] = g;
        gj["name"] = scene.lights[std::size_t(g)].name;
        gj["interpolation"] = std::string(toString(light.table.interpolation));
        // The flux is recomputed here (the dump is const): the same core functions as the tab.
        PhotometryUi scratch;
        const FluxFacts& f = fluxFacts(scratch, scene, g);
        gj["ies"] = f.file.empty() ? Json(nullptr) : Json(f.file);
        gj["headline"] = f.headline;
        gj["declared_lumens"] = f.declaredLumens;
        gj["integrated_lumens"] = f.integratedLumens;
        gj["integrated_lumens_bilinear"] = f.integratedBilinear;
        gj["peak_cd"] = f.peakCandela;
        Json sections = Json::array();
        for (double c : {ui.planeDeg, ui.planeDeg + 90}) {
            const double phi = lightFramePhiOfCPlane(c);
            const PolarSection s = polarSection(light.table, phi, 360);
            Json pts = Json::array();
            for (std::size_t k = 0; k < s.points.size(); k += 10)
                pts.push_back({{"angle_deg", s.points[k].angleDeg}, {"cd", s.points[k].intensity}});
            sections.push_back({{"c_deg", std::fmod(c, 360.0)},
                                {"opposite_c_deg", std::fmod(c + 180, 360.0)},
                                {"phi_deg", phi},
                                {"max_cd", s.maxIntensity},
                                {"points", pts}});
        }
        gj["sections"] = sections;
        const DistributionMesh mesh = distributionMesh(light.table, 24, 48);
        gj["solid"] = {{"vertices", mesh.points.size()}, {"max_cd", mesh.maxIntensity}};
        j["goniometric"] = gj;
    } else {
        j["goniometric"] = nullptr;
    }

    Json areas = Json::array();
    if (const Pin* pin = ctx.state.selected()) {
        for (const auto& c : areaSampleChecks(scene, *pin)) {
            Json pts = Json::array();
            for (const auto& s : c.samples)
                pts.push_back({{"y", vec(s.y)},
                               {"l", vec(s.l)},
                               {"weight", s.weight},
                               {"status", statusName(s.status)},
                               {"screen", point2(ui::projectToScreen(scene.camera, s.y, ctx.view))}});
            areas.push_back({{"light", c.light},
                             {"name", scene.lights[std::size_t(c.light)].name},
                             {"estimator", std::string(toString(c.estimator))},
                             {"count", c.samples.size()},
                             {"emitting", c.emitting},
                             {"below_horizon", c.belowHorizon},
                             {"back_of_light", c.backOfLight},
                             {"missed_light", c.missed},
                             {"diffuse", rgb(c.diffuseShown)},
                             {"diffuse_closed_form", rgb(c.diffuseClosed)},
                             {"diffuse_sampled", rgb(c.diffuseSampled)},
                             {"relative_error", c.relativeError},
                             {"points", pts}});
        }
    }
    j["area_samples"] = areas;
    return j;
}

void photometryAction(AppContext& ctx, const nlohmann::json& args) {
    LabState& st = ctx.state;
    PhotometryUi& ui = ctx.photometry;
    if (args.contains("light")) {
        const auto& l = args["light"];
        int index = -1;
        if (l.is_number_integer())
            index = l.get<int>();
        else if (l.is_string())
            for (int i = 0; i < int(st.scene.lights.size()); ++i)
                if (st.scene.lights[std::size_t(i)].name == l.get<std::string>()) index = i;
        if (index < 0 || index >= int(st.scene.lights.size()))
            throw std::invalid_argument("no light " + l.dump() + " in this scene");
        st.selectedLight = index;
    }
    if (args.contains("plane_deg")) {
        if (!args["plane_deg"].is_number()) throw std::invalid_argument("\"plane_deg\" must be a number (degrees)");
        const double phi = args["plane_deg"].get<double>();
        if (!(phi >= 0 && phi <= 180)) throw std::invalid_argument("\"plane_deg\" must lie in [0, 180]");
        ui.planeDeg = phi;
    }
    if (args.contains("solid_in_view")) {
        if (!args["solid_in_view"].is_boolean()) throw std::invalid_argument("\"solid_in_view\" must be true or false");
        ui.solidInView = args["solid_in_view"].get<bool>();
    }
    if (args.contains("orbit")) {
        const auto& o = args["orbit"];
        if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number())
            throw std::invalid_argument("\"orbit\" must be [yaw, pitch] (degrees)");
        ui.yawDeg += o[0].get<double>();
        ui.pitchDeg = std::clamp(ui.pitchDeg + o[1].get<double>(), -85.0, 85.0);
    }
    if (args.contains("area_shape") || args.contains("area_scale")) {
        const int index = st.selectedLight;
        if (index < 0 || index >= int(st.scene.lights.size()) ||
            !std::holds_alternative<AreaLight>(st.scene.lights[std::size_t(index)].source))
            throw std::invalid_argument(
                "\"area_shape\" and \"area_scale\" edit the selected light, which is not an area light");
        auto& a = std::get<AreaLight>(st.scene.lights[std::size_t(index)].source);
        if (args.contains("area_shape")) {
            const std::string name = args["area_shape"].is_string() ? args["area_shape"].get<std::string>() : "";
            bool found = false;
            for (auto s : {AreaShape::Rectangle, AreaShape::Disk, AreaShape::Polygon})
                if (toString(s) == name) {
                    setAreaShape(a, s);
                    found = true;
                }
            if (!found) throw std::invalid_argument("\"area_shape\" must be rectangle, disk or polygon");
        }
        if (args.contains("area_scale")) {
            if (!args["area_scale"].is_number() || !(args["area_scale"].get<double>() > 0))
                throw std::invalid_argument("\"area_scale\" must be a number > 0");
            scaleAreaLight(a, args["area_scale"].get<double>());
        }
        st.revisions.lightingChanged();
    }
    if (args.contains("interpolation")) {
        const int g = shownGoniometricLight(st.scene, st.selectedLight);
        if (g < 0) throw std::invalid_argument("\"interpolation\": the scene has no goniometric light");
        const std::string name = args["interpolation"].is_string() ? args["interpolation"].get<std::string>() : "";
        const TableInterpolation modes[] = {TableInterpolation::Nearest, TableInterpolation::Bilinear,
                                            TableInterpolation::CatmullRom};
        bool found = false;
        for (auto m : modes)
            if (toString(m) == name) {
                std::get<GoniometricLight>(st.scene.lights[std::size_t(g)].source).table.interpolation = m;
                found = true;
            }
        if (!found) throw std::invalid_argument("\"interpolation\" must be nearest, bilinear or catmull-rom");
        st.revisions.lightingChanged();
    }
    ctx.bottomTab = BottomTab::Light;
    ctx.bottomTabForced = true;
}

}  // namespace lightlab::lab
