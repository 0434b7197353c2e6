// The names of the enums as they appear in scene files and on the command line.
#include "lightlab/camera.hpp"
#include "lightlab/lighting_model.hpp"
#include "lightlab/render.hpp"
#include "lightlab/skip_reason.hpp"

namespace lightlab {

std::string_view toString(LightingModel m) {
    switch (m) {
        case LightingModel::Lambert: return "lambert";
        case LightingModel::Phong: return "phong";
        case LightingModel::BlinnPhong: return "blinn-phong";
    }
    return "?";
}
std::string_view toString(DisplayMode d) { return d == DisplayMode::Clamp ? "clamp" : "preserve-hue"; }
std::string_view toString(ViewerMode v) { return v == ViewerMode::Local ? "local" : "infinite"; }
std::string_view toString(Projection p) { return p == Projection::Perspective ? "perspective" : "orthographic"; }

std::optional<LightingModel> parseLightingModel(std::string_view s) {
    if (s == "lambert") return LightingModel::Lambert;
    if (s == "phong") return LightingModel::Phong;
    if (s == "blinn-phong") return LightingModel::BlinnPhong;
    return std::nullopt;
}
std::optional<DisplayMode> parseDisplayMode(std::string_view s) {
    if (s == "clamp") return DisplayMode::Clamp;
    if (s == "preserve-hue") return DisplayMode::PreserveHue;
    return std::nullopt;
}
std::optional<ViewerMode> parseViewerMode(std::string_view s) {
    if (s == "local") return ViewerMode::Local;
    if (s == "infinite") return ViewerMode::Infinite;
    return std::nullopt;
}

std::string_view toString(Term t) {
    switch (t) {
        case Term::Ambient: return "ambient";
        case Term::Diffuse: return "diffuse";
        case Term::Specular: return "specular";
        case Term::Total: return "total";
    }
    return "?";
}
std::optional<Term> parseTerm(std::string_view s) {
    for (Term t : {Term::Ambient, Term::Diffuse, Term::Specular, Term::Total})
        if (s == toString(t)) return t;
    return std::nullopt;
}
std::string_view toString(ShadingImpl i) {
    switch (i) {
        case ShadingImpl::Explained: return "explained";
        case ShadingImpl::Fast: return "fast";
        case ShadingImpl::Student: return "student";
    }
    return "?";
}
std::optional<ShadingImpl> parseShadingImpl(std::string_view s) {
    for (ShadingImpl i : {ShadingImpl::Explained, ShadingImpl::Fast, ShadingImpl::Student})
        if (s == toString(i)) return i;
    return std::nullopt;
}

std::string_view skipReasonId(SkipReason r) {
    switch (r) {
        case SkipReason::None: return "none";
        case SkipReason::LightBehindSurface: return "light_behind_surface";
        case SkipReason::OutsideSpotCone: return "outside_spot_cone";
        case SkipReason::OutsideGoniometricTable: return "outside_goniometric_table";
        case SkipReason::LightAtSurfacePoint: return "light_at_surface_point";
        case SkipReason::LightDisabled: return "light_disabled";
        case SkipReason::ZeroIntensity: return "zero_intensity";
        case SkipReason::LambertModel: return "lambert_model";
        case SkipReason::ZeroSpecularColor: return "zero_specular_color";
        case SkipReason::AreaLightFacingAway: return "area_light_facing_away";
    }
    return "?";
}

std::string_view skipReasonSentence(SkipReason r) {
    switch (r) {
        case SkipReason::None: return "";
        case SkipReason::LightBehindSurface:
            return "n·l <= 0: the light is behind the surface, so it adds neither diffuse nor specular light.";
        case SkipReason::OutsideSpotCone:
            return "cos(alpha) < cos(cutoff): the point lies outside the spot's cone, the spot delivers nothing.";
        case SkipReason::OutsideGoniometricTable:
            return "The direction lies outside the goniometric table's angles: intensity 0.";
        case SkipReason::LightAtSurfacePoint:
            return "The light sits on the shaded point: l has no direction, the light is skipped.";
        case SkipReason::LightDisabled: return "The light is switched off.";
        case SkipReason::ZeroIntensity: return "The light delivers intensity 0 here.";
        case SkipReason::LambertModel: return "The model is Lambert: no specular term.";
        case SkipReason::ZeroSpecularColor: return "The specular colour r_s is 0: no specular term.";
        case SkipReason::AreaLightFacingAway: return "The one-sided area light faces away from the point.";
    }
    return "";
}

}  // namespace lightlab
