#include "app/ui/value_rows.hpp"

#include "app/ui/photometry_view.hpp"
#include "app/views/inspection.hpp"
#include "app/views/steps.hpp"
#include "lightlab/display.hpp"

namespace lightlab::lab {

namespace {
std::vector<double> v3(const Vec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> rgb(const Color& c) { return {c.r, c.g, c.b}; }
}  // namespace

std::vector<ValueRow> valueRows(const Scene& scene, const Pin& pin, const ShadeResult& r, const Translator& tr) {
    using K = ValueRow::Kind;
    std::vector<ValueRow> rows;
    auto row = [&](std::string key, const char* labelKey, K kind, std::vector<double> values,
                   VectorTag vec = VectorTag::None, int light = -1, const char* tipKey = nullptr) {
        ValueRow v;
        v.key = std::move(key);
        v.label = tr(labelKey);
        v.kind = kind;
        v.values = std::move(values);
        v.vector = vec;
        v.light = light;
        if (tipKey) v.tooltip = tr(tipKey);
        rows.push_back(std::move(v));
    };
    auto text = [&](std::string key, const char* labelKey, std::string value, int light = -1) {
        ValueRow v;
        v.key = std::move(key);
        v.label = tr(labelKey);
        v.kind = K::Text;
        v.text = std::move(value);
        v.light = light;
        rows.push_back(std::move(v));
    };
    auto heading = [&](std::string label, int light) {
        ValueRow v;
        v.kind = K::Heading;
        v.label = std::move(label);
        v.light = light;
        rows.push_back(std::move(v));
    };

    heading(tr("values.point"), -1);
    row("pixel", "values.pixel", K::Scalar, {double(pin.px), double(pin.py)});
    row("x", "values.x", K::Vector, v3(r.x));
    row("n", "values.n", K::Vector, v3(r.n), VectorTag::N);
    row("e", "values.e", K::Vector, v3(r.e), VectorTag::E, -1, "tip.e");
    row("n_dot_e", "values.n_dot_e", K::Scalar, {r.nDotE});
    row("ambient", "values.ambient", K::Colour, rgb(r.ambient), VectorTag::None, -1, "tip.ambient");

    for (const auto& t : r.lights) {
        const int j = t.lightIndex;
        const Light& light = scene.lights[std::size_t(j)];
        const std::string p = "lights[" + std::to_string(j) + "].";
        heading(format(tr("values.light_heading"), {std::to_string(j + 1), light.name,
                                                    tr(std::string("light.") + std::string(lightTypeName(light)))}),
                j);
        row(p + "l", "values.l", K::Vector, v3(t.l), VectorTag::L, j, "tip.l");
        row(p + "r", "values.r", K::Vector, v3(t.r), VectorTag::R, j, "tip.r");
        row(p + "h", "values.h", K::Vector, v3(t.h), VectorTag::H, j, "tip.h");
        row(p + "distance", "values.distance", K::Scalar, {t.distance}, VectorTag::None, j);
        row(p + "n_dot_l", "values.n_dot_l", K::Scalar, {t.nDotL}, VectorTag::None, j);
        row(p + "n_dot_l_clamped", "values.n_dot_l_clamped", K::Scalar, {t.lambert}, VectorTag::None, j, "tip.clamp");
        row(p + "phi_deg", "values.phi", K::Angle, {phiDegrees(r, t)}, VectorTag::None, j, "tip.phi");
        row(p + "r_dot_e", "values.r_dot_e", K::Scalar, {t.rDotE}, VectorTag::None, j);
        row(p + "n_dot_h", "values.n_dot_h", K::Scalar, {t.nDotH}, VectorTag::None, j);
        row(p + "theta_deg", r.model == LightingModel::BlinnPhong ? "values.theta_blinn" : "values.theta", K::Angle,
            {thetaDegrees(r, t)}, VectorTag::None, j, "tip.theta");
        row(p + "specular_base", "values.specular_base", K::Scalar, {t.specularBase}, VectorTag::None, j);
        row(p + "specular_factor", "values.specular_factor", K::Scalar, {t.specularFactor}, VectorTag::None, j,
            "tip.specular_factor");
        row(p + "attenuation", "values.attenuation", K::Scalar, {t.attenuation}, VectorTag::None, j, "tip.attenuation");
        row(p + "spot", "values.spot", K::Scalar, {t.spot}, VectorTag::None, j, "tip.spot");
        row(p + "cos_alpha", "values.cos_alpha", K::Scalar, {t.cosAlpha}, VectorTag::None, j);
        row(p + "delivered", "values.delivered", K::Colour, rgb(t.delivered), VectorTag::None, j, "tip.delivered");
        row(p + "diffuse", "values.diffuse", K::Colour, rgb(t.diffuse), VectorTag::None, j, "tip.diffuse");
        row(p + "specular", "values.specular", K::Colour, rgb(t.specular), VectorTag::None, j, "tip.specular");
        if (t.samples > 1) row(p + "samples", "values.samples", K::Scalar, {double(t.samples)}, VectorTag::None, j);
        appendAreaLightRows(rows, scene, pin, r, j, tr);  // closed form next to the estimate (area lights only)
        text(p + "skipped_diffuse", "values.skipped_diffuse",
             t.skippedDiffuse == SkipReason::None ? std::string("—") : skipText(t.skippedDiffuse, tr), j);
        text(p + "skipped_specular", "values.skipped_specular",
             t.skippedSpecular == SkipReason::None ? std::string("—") : skipText(t.skippedSpecular, tr), j);
    }

    heading(tr("values.result"), -1);
    row("diffuse", "values.diffuse_sum", K::Colour, rgb(r.diffuseSum));
    row("specular", "values.specular_sum", K::Colour, rgb(r.specularSum));
    row("total", "values.total", K::Colour, rgb(r.total), VectorTag::None, -1, "tip.total");
    row("display", "values.display", K::Colour, rgb(r.displayed), VectorTag::None, -1, "tip.display");
    row("display_8bit", "values.display_8bit", K::Colour,
        {double(toLevel8(r.displayed.r)), double(toLevel8(r.displayed.g)), double(toLevel8(r.displayed.b))});
    return rows;
}

}  // namespace lightlab::lab
