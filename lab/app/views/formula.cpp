#include "app/views/formula.hpp"

#include <algorithm>

#include "lightlab/display.hpp"

namespace lightlab::lab {

std::string FormulaLine::text() const {
    std::string s;
    for (const auto& seg : segments) s += seg.text;
    return s;
}

std::string Formula::text() const {
    std::string s;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i) s += "\n";
        s += lines[i].text();
    }
    return s;
}

FormulaLine symbolicFormula(LightingModel model) {
    FormulaLine line;
    auto add = [&](std::string text, TermTag term = TermTag::None) {
        const bool exponent = text.starts_with('^');
        line.segments.push_back({std::move(text), term, -1, exponent});
    };
    add("I = ");
    add("r_d∘I_a", TermTag::Ambient);
    add(" + Σ_j ");
    add("I_j", TermTag::Intensity);
    add("·");
    add("att_j", TermTag::Attenuation);
    add("·");
    add("spot_j", TermTag::Spot);
    add(model == LightingModel::Lambert ? " ∘ " : " ∘ (");
    add("r_d·", TermTag::Diffuse);
    add("max(0, n·l_j)", TermTag::NDotL);
    if (model == LightingModel::Lambert) return line;
    add(" + ");
    add("r_s·", TermTag::Specular);
    if (model == LightingModel::Phong) {
        add("max(0, r_j·e)", TermTag::SpecularBase);
        add("^p", TermTag::SpecularPower);
    } else {
        add("max(0, n·h_j)", TermTag::SpecularBase);
        add("^q", TermTag::SpecularPower);
    }
    add(")");
    return line;
}

Formula buildFormula(const Scene& scene, const Material& material, const ShadeResult& result, const Translator& tr) {
    Formula f;
    f.lines.push_back(symbolicFormula(result.model));

    FormulaLine ambient;
    ambient.segments = {{"r_d∘I_a = ", TermTag::Ambient, -1},
                        {rgbText(material.diffuse) + "∘" + rgbText(scene.ambient) + " = " + rgbText(result.ambient),
                         TermTag::Ambient, -1}};
    f.lines.push_back(ambient);

    for (const auto& t : result.lights) {
        const int j = t.lightIndex;
        const Light& light = scene.lights[std::size_t(j)];
        FormulaLine line;
        auto add = [&](std::string text, TermTag term = TermTag::None) {
            const bool exponent = text.starts_with('^');
            line.segments.push_back({std::move(text), term, j, exponent});
        };
        add("j=" + std::to_string(j + 1) + " '" + light.name + "': ");
        const SkipReason skip = t.skippedDiffuse;
        if (skip == SkipReason::LightDisabled || skip == SkipReason::OutsideSpotCone ||
            skip == SkipReason::OutsideGoniometricTable || skip == SkipReason::LightAtSurfacePoint ||
            skip == SkipReason::AreaLightFacingAway) {
            add("0  (" + skipText(skip, tr) + ")",
                skip == SkipReason::OutsideSpotCone ? TermTag::Spot : TermTag::Intensity);
            f.lines.push_back(line);
            continue;
        }
        if (auto* area = std::get_if<AreaLight>(&light.source)) {
            // Sums over the light's samples (each with its own l): the factors do not multiply out,
            // so the line names the sums and gives their values.
            const bool closed = area->diffuseEstimator == AreaEstimator::ClosedForm;
            add(closed ? "r_d∘L·∫max(0, n·l)dω" : "Σ_k f_k∘r_d·max(0, n·l_k)", TermTag::Diffuse);
            if (result.model != LightingModel::Lambert) {
                add(" + ");
                add("Σ_k f_k∘r_s·S_k", TermTag::Specular);
            }
            add(" = ");
            add(rgbText(t.diffuse), TermTag::Diffuse);
            if (result.model != LightingModel::Lambert) {
                add(" + ");
                add(rgbText(t.specular), TermTag::Specular);
            }
            add(format(tr("formula.area_samples"), {std::to_string(t.samples)}));
            f.lines.push_back(line);
            continue;
        }
        std::visit(
            [&](const auto& l) {
                if constexpr (requires { l.intensity; }) add(rgbText(l.intensity), TermTag::Intensity);
            },
            light.source);
        add("·");
        add(num(t.attenuation), TermTag::Attenuation);
        add("·");
        add(num(t.spot), TermTag::Spot);
        add(result.model == LightingModel::Lambert ? " ∘ " : " ∘ (");
        add(rgbText(material.diffuse) + "·", TermTag::Diffuse);
        add(num(t.lambert), TermTag::NDotL);
        if (result.model != LightingModel::Lambert) {
            add(" + ");
            add(rgbText(material.specular) + "·", TermTag::Specular);
            add(num(t.specularBase), TermTag::SpecularBase);
            add(std::string("^") + numShort(material.shininess), TermTag::SpecularPower);
            add(")");
        }
        add(" = ");
        add(rgbText(t.diffuse), TermTag::Diffuse);
        if (result.model != LightingModel::Lambert) {
            add(" + ");
            add(rgbText(t.specular), TermTag::Specular);
        }
        if (!(t.nDotL > 0)) add("  (" + skipText(SkipReason::LightBehindSurface, tr) + ")", TermTag::NDotL);
        f.lines.push_back(line);
    }

    // The total, in pieces so that a narrow panel can wrap it.
    FormulaLine total;
    total.segments = {
        {"I = ", TermTag::Sum, -1},
        {rgbText(result.ambient), TermTag::Sum, -1},
        {" + " + rgbText(result.diffuseSum), TermTag::Sum, -1},
        {" + " + rgbText(result.specularSum), TermTag::Sum, -1},
        {" = " + rgbText(result.total), TermTag::Sum, -1},
        {"  →  " +
             std::string(tr(result.displayMode == DisplayMode::Clamp ? "formula.clamp" : "formula.preserve_hue")) +
             ": " + rgbText(result.displayed),
         TermTag::Display, -1}};
    f.lines.push_back(total);
    return f;
}

std::vector<std::size_t> wrapBefore(const FormulaLine& line, const std::vector<float>& widths, float available,
                                    float indent) {
    std::vector<std::size_t> breaks;
    const std::size_t n = std::min(line.segments.size(), widths.size());
    float x = 0;  // the width used on the current line
    for (std::size_t i = 0; i < n; ++i) {
        if (line.segments[i].glued || i == 0) {
            x += widths[i];
            continue;
        }
        // The segment and the ones glued to it move together.
        float group = widths[i];
        for (std::size_t k = i + 1; k < n && line.segments[k].glued; ++k) group += widths[k];
        const float start = breaks.empty() ? 0 : indent;
        if (x + group > available && x > start) {
            breaks.push_back(i);
            x = indent;
        }
        x += widths[i];
    }
    return breaks;
}

bool isHighlighted(const FormulaSegment& segment, const Step& step) {
    if (segment.term == TermTag::None) return false;
    if (std::find(step.terms.begin(), step.terms.end(), segment.term) == step.terms.end()) return false;
    return segment.light < 0 || step.light < 0 || segment.light == step.light;
}

}  // namespace lightlab::lab
