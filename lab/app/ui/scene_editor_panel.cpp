// The scene editor: model, viewer and display step; ambient light; every light (add, remove, edit
// each type's parameters); each object's material; load and save scene files. Widgets write straight
// into LabState::scene and report what they changed (lighting or geometry) to Revisions. Values that
// the scene format forbids (a zero axis, attenuation [0, 0, 0]) are not accepted: the old value stays.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/i18n/labels.hpp"
#include "app/state/scene_edits.hpp"
#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/photometry_view.hpp"

namespace lightlab::lab::ui {

namespace {

bool editVec3(const char* label, Vec3& v, float speed = 0.02f) {
    double tmp[3] = {v.x, v.y, v.z};
    if (!ImGui::DragScalarN(label, ImGuiDataType_Double, tmp, 3, speed, nullptr, nullptr, "%.3f")) return false;
    for (double x : tmp)
        if (!std::isfinite(x)) return false;
    v = Vec3(tmp[0], tmp[1], tmp[2]);
    return true;
}

/// A direction: edited as three numbers, kept unit; a zero vector is refused.
bool editDirection(const char* label, Vec3& v) {
    Vec3 tmp = v;
    if (!editVec3(label, tmp, 0.01f)) return false;
    auto unit = tryNormalize(tmp);
    if (!unit) return false;
    v = *unit;
    return true;
}

/// A colour that may exceed 1 (intensities, HDR), never negative.
bool editColor(const char* label, Color& c) {
    float tmp[3] = {float(c.r), float(c.g), float(c.b)};
    if (!ImGui::ColorEdit3(label, tmp, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) return false;
    for (float v : tmp)
        if (!std::isfinite(v)) return false;
    c = Color(std::max(0.0f, tmp[0]), std::max(0.0f, tmp[1]), std::max(0.0f, tmp[2]));
    return true;
}

bool editDouble(const char* label, double& v, double lo, double hi, const char* fmt = "%.3f",
                bool logarithmic = false) {
    double tmp = v;
    if (!ImGui::SliderScalar(label, ImGuiDataType_Double, &tmp, &lo, &hi, fmt,
                             logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None))
        return false;
    if (!std::isfinite(tmp)) return false;
    v = std::clamp(tmp, lo, hi);
    return true;
}

bool editAttenuation(const Services& ctx, Attenuation& a) {
    double k[3] = {a.constant, a.linear, a.quadratic};
    const double zero = 0, big = 100;
    if (!ImGui::DragScalarN(ctx.tr("editor.attenuation"), ImGuiDataType_Double, k, 3, 0.01f, &zero, &big, "%.3f"))
        return false;
    for (double& x : k) {
        if (!std::isfinite(x)) return false;
        x = std::clamp(x, 0.0, 100.0);
    }
    if (k[0] == 0 && k[1] == 0 && k[2] == 0) return false;  // 1/0: not a valid attenuation
    a.constant = k[0];
    a.linear = k[1];
    a.quadratic = k[2];
    return true;
}

void lightEditor(const Services& ctx, Light& light, bool& changed) {
    const auto& tr = ctx.tr;
    std::visit(
        [&](auto& l) {
            using T = std::decay_t<decltype(l)>;
            if constexpr (std::is_same_v<T, PointLight>) {
                changed |= editVec3(tr("editor.position"), l.position);
                changed |= editColor(tr("editor.intensity"), l.intensity);
                changed |= editAttenuation(ctx, l.attenuation);
            } else if constexpr (std::is_same_v<T, DirectionalLight>) {
                changed |= editDirection(tr("editor.direction"), l.direction);
                helpMarker(tr("editor.direction_tip"));
                changed |= editColor(tr("editor.intensity"), l.intensity);
            } else if constexpr (std::is_same_v<T, SpotLight>) {
                changed |= editVec3(tr("editor.position"), l.position);
                changed |= editDirection(tr("editor.axis"), l.axis);
                changed |= editDouble(tr("editor.cutoff"), l.cutoffDeg, 0.5, 180, "%.1f°");
                changed |= editDouble(tr("editor.exponent"), l.exponent, 0, 500, "%.1f", true);
                helpMarker(tr("editor.spot_tip"));
                changed |= editColor(tr("editor.intensity"), l.intensity);
                changed |= editAttenuation(ctx, l.attenuation);
            } else if constexpr (std::is_same_v<T, GoniometricLight>) {
                changed |= editVec3(tr("editor.position"), l.position);
                if (editDirection(tr("editor.axis"), l.axis)) {
                    // Keep φ = 0 perpendicular to the axis.
                    l.phiZero = normalizeOr(l.phiZero - glm::dot(l.phiZero, l.axis) * l.axis, anyPerpendicular(l.axis));
                    changed = true;
                }
                changed |= editColor(tr("editor.intensity"), l.intensity);
                changed |= editAttenuation(ctx, l.attenuation);
                int interp = int(l.table.interpolation);
                const char* names[] = {"nearest", "bilinear", "catmull-rom"};
                if (ImGui::Combo(tr("editor.interpolation"), &interp, names, 3)) {
                    l.table.interpolation = TableInterpolation(interp);
                    changed = true;
                }
                ImGui::TextDisabled(
                    "%s", format(tr("editor.table_info"),
                                 {std::to_string(l.table.thetaDeg.size()), std::to_string(l.table.phiDeg.size()),
                                  l.sourceFile.empty() ? std::string("—") : l.sourceFile})
                              .c_str());
            } else if constexpr (std::is_same_v<T, AreaLight>) {
                int shape = int(l.shape);
                const char* shapes[] = {tr("editor.shape_rectangle"), tr("editor.shape_disk"),
                                        tr("editor.shape_polygon")};
                // Switching keeps the centre, the front side and the area (a new polygon is a regular hexagon).
                if (ImGui::Combo(tr("editor.shape"), &shape, shapes, 3)) changed |= setAreaShape(l, AreaShape(shape));
                changed |= editVec3(tr("editor.center"), l.center);
                if (l.shape == AreaShape::Rectangle) {
                    Vec3 u = l.edgeU, v = l.edgeV;
                    if (editVec3(tr("editor.edge_u"), u) && glm::length(glm::cross(u, l.edgeV)) > 1e-6) {
                        l.edgeU = u;
                        changed = true;
                    }
                    if (editVec3(tr("editor.edge_v"), v) && glm::length(glm::cross(l.edgeU, v)) > 1e-6) {
                        l.edgeV = v;
                        changed = true;
                    }
                } else if (l.shape == AreaShape::Disk) {
                    changed |= editDirection(tr("editor.disk_normal"), l.diskNormal);
                    changed |= editDouble(tr("editor.radius"), l.radius, 0.01, 20, "%.3f", true);
                } else {
                    ImGui::TextDisabled(
                        "%s", format(tr("editor.polygon_info"), {std::to_string(l.polygonOffsets.size())}).c_str());
                    // The vertices are edited as a whole: scaled about the centre (they stay convex and planar).
                    float factor = 1;
                    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::CalcTextSize("(?)").x -
                                            ImGui::GetStyle().ItemSpacing.x);
                    if (ImGui::DragFloat(tr("editor.polygon_scale"), &factor, 0.005f, 0.5f, 2.0f, "× %.3f") &&
                        factor > 0 && factor != 1) {
                        scaleAreaLight(l, factor);
                        changed = true;
                    }
                    helpMarker(tr("editor.polygon_scale_tip"));
                }
                changed |= editColor(tr("editor.radiance"), l.radiance);
                int samples = l.samples;
                if (ImGui::SliderInt(tr("editor.samples"), &samples, 1, 256)) {
                    l.samples = std::clamp(samples, 1, 256);
                    changed = true;
                }
                // Diffuse may use the closed form; specular is always sampled.
                // In the order of AreaEstimator, which the combos' indices are.
                const std::string names[] = {
                    lab::label(AreaEstimator::ClosedForm, tr), lab::label(AreaEstimator::Stratified, tr),
                    lab::label(AreaEstimator::UniformArea, tr), lab::label(AreaEstimator::SolidAngle, tr)};
                const char* estimators[] = {names[0].c_str(), names[1].c_str(), names[2].c_str(), names[3].c_str()};
                int diffuse = int(l.diffuseEstimator);
                if (ImGui::Combo(tr("editor.diffuse_estimator"), &diffuse, estimators, 4)) {
                    l.diffuseEstimator = AreaEstimator(diffuse);
                    changed = true;
                }
                int specular = int(l.specularEstimator) - 1;
                // Narrower by the (?) after it, so that the row keeps within the panel.
                ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::CalcTextSize("(?)").x -
                                        ImGui::GetStyle().ItemSpacing.x);
                if (ImGui::Combo(tr("editor.specular_estimator"), &specular, estimators + 1, 3)) {
                    l.specularEstimator = AreaEstimator(specular + 1);
                    changed = true;
                }
                helpMarker(tr("editor.estimator_tip"));
                changed |= ImGui::Checkbox(tr("editor.two_sided"), &l.twoSided);
            }
        },
        light.source);
}

}  // namespace

namespace {
/// The fields leave room for the widest label of this language and a (?) after it, so no row
/// reaches past the panel (German labels are the longer ones); at most 45 % of the panel.
float labelRoom(const Translator& tr) {
    float labels = 0;
    for (const char* key : {"editor.ambient",
                            "editor.attenuation",
                            "editor.axis",
                            "editor.background",
                            "editor.camera_position",
                            "editor.camera_target",
                            "editor.center",
                            "editor.cutoff",
                            "editor.diffuse_estimator",
                            "editor.direction",
                            "editor.disk_normal",
                            "editor.display",
                            "editor.edge_u",
                            "editor.edge_v",
                            "editor.exponent",
                            "editor.fov",
                            "editor.intensity",
                            "editor.interpolation",
                            "editor.model",
                            "editor.name",
                            "editor.polygon_scale",
                            "editor.position",
                            "editor.r_d",
                            "editor.r_s",
                            "editor.radiance",
                            "editor.radius",
                            "editor.samples",
                            "editor.shape",
                            "editor.shininess_p",
                            "editor.shininess_q",
                            "editor.specular_estimator",
                            "editor.variant",
                            "editor.viewer"})
        labels = std::max(labels, ImGui::CalcTextSize(tr(key)).x);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float reserved = labels + style.ItemInnerSpacing.x + style.ItemSpacing.x + ImGui::CalcTextSize("(?)").x + 4;
    return std::clamp(reserved, 150.0f, 0.45f * ImGui::GetContentRegionAvail().x);
}

/// The scene's file: its path, load, save, back to the file, and the file's variants. Returns the
/// path to open when Load was pressed.
std::optional<std::string> fileSection(LabState& st, ViewState& view, const Translator& tr) {
    std::optional<std::string> open;
    if (!ImGui::CollapsingHeader(tr("editor.file"), ImGuiTreeNodeFlags_DefaultOpen)) return open;
    if (view.filePath.empty()) view.filePath = st.scenePath;
    // The path on a line of its own, as wide as the panel (a scene's path is longer than a value).
    ImGui::TextUnformatted(tr("editor.path"));
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##path", &view.filePath);
    if (ImGui::IsItemHovered() && !ImGui::IsItemActive()) ImGui::SetTooltip("%s", view.filePath.c_str());
    if (ImGui::Button(tr("editor.load"))) open = view.filePath;  // a new file changes every part of the lab
    ImGui::SameLine();
    if (ImGui::Button(tr("editor.save"))) saveSceneFile(st, view.filePath);
    ImGui::SameLine();
    if (ImGui::Button(tr("editor.reset"))) selectVariant(st, st.variant);
    helpMarker(tr("editor.save_tip"));
    if (!st.status.empty())
        ImGui::TextColored(ImVec4(0.5f, 1, 0.5f, 1), "%s", format(tr("editor.saved"), {st.status}).c_str());
    if (st.loaded.variants.empty()) return open;
    const std::string current = variantLabel(st, st.variant, tr);
    if (ImGui::BeginCombo(tr("editor.variant"), st.variant < 0 ? tr("editor.base_scene") : current.c_str())) {
        if (ImGui::Selectable(tr("editor.base_scene"), st.variant < 0)) selectVariant(st, -1);
        for (int k = 0; k < int(st.loaded.variants.size()); ++k)
            if (ImGui::Selectable((variantLabel(st, k, tr) + "##v" + std::to_string(k)).c_str(), k == st.variant))
                selectVariant(st, k);
        ImGui::EndCombo();
    }
    return open;
}

/// The lighting model, the viewer, the display step, false colour, ambient and background.
/// Returns whether the lighting changed.
bool modelSection(LabState& st, const Translator& tr) {
    if (!ImGui::CollapsingHeader(tr("editor.model_section"), ImGuiTreeNodeFlags_DefaultOpen)) return false;
    Scene& scene = st.scene;
    bool lighting = false;
    int model = int(scene.model);
    const char* models[] = {tr("model.lambert"), tr("model.phong"), tr("model.blinn_phong")};
    if (ImGui::Combo(tr("editor.model"), &model, models, 3)) {
        scene.model = LightingModel(model);
        lighting = true;
    }
    helpMarker(tr("editor.model_tip"));
    int viewer = int(scene.camera.viewer);
    const char* viewers[] = {tr("viewer.local"), tr("viewer.infinite")};
    if (ImGui::Combo(tr("editor.viewer"), &viewer, viewers, 2)) {
        scene.camera.viewer = ViewerMode(viewer);
        lighting = true;
    }
    helpMarker(tr("editor.viewer_tip"));
    int display = int(scene.display);
    const char* displays[] = {tr("display.clamp"), tr("display.preserve_hue")};
    if (ImGui::Combo(tr("editor.display"), &display, displays, 2)) {
        scene.display = DisplayMode(display);
        lighting = true;
    }
    helpMarker(tr("editor.display_tip"));
    if (ImGui::Checkbox(tr("editor.false_colour"), &st.falseColour)) lighting = true;
    helpMarker(tr("editor.false_colour_tip"));
    lighting |= editColor(tr("editor.ambient"), scene.ambient);
    helpMarker(tr("editor.ambient_tip"));
    lighting |= editColor(tr("editor.background"), scene.background);
    return lighting;
}

/// Each object's r_d, r_s and shininess. Returns whether the lighting changed.
bool materialsSection(Scene& scene, const Translator& tr) {
    if (!ImGui::CollapsingHeader(tr("editor.materials"), ImGuiTreeNodeFlags_DefaultOpen)) return false;
    bool lighting = false;
    for (int i = 0; i < int(scene.objects.size()); ++i) {
        SceneObject& object = scene.objects[std::size_t(i)];
        ImGui::PushID(i);
        ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%s (%s)", object.name.c_str(),
                           std::string(shapeName(object.shape)).c_str());
        lighting |= editColor(tr("editor.r_d"), object.material.diffuse);
        lighting |= editColor(tr("editor.r_s"), object.material.specular);
        lighting |=
            editDouble(scene.model == LightingModel::BlinnPhong ? tr("editor.shininess_q") : tr("editor.shininess_p"),
                       object.material.shininess, 0, 2048, "%.1f", true);
        ImGui::PopID();
    }
    return lighting;
}

/// Add a light, and per light: on/off, name, its type's parameters, remove. Returns whether the
/// lighting changed.
bool lightsSection(LabState& st, ViewState& view, const Services& ctx) {
    const auto& tr = ctx.tr;
    if (!ImGui::CollapsingHeader(tr("editor.lights"), ImGuiTreeNodeFlags_DefaultOpen)) return false;
    Scene& scene = st.scene;
    bool lighting = false;
    int& addType = view.addLightType;
    const char* types[] = {tr("light.point"), tr("light.directional"), tr("light.spot"), tr("light.goniometric"),
                           tr("light.area")};
    ImGui::SetNextItemWidth(140);
    ImGui::Combo("##addtype", &addType, types, 5);
    ImGui::SameLine();
    if (ImGui::Button(tr("editor.add_light"))) {
        scene.lights.push_back(newLight(LightType(addType), scene));
        st.selectedLight = int(scene.lights.size()) - 1;
        lighting = true;
    }
    int remove = -1;
    for (int j = 0; j < int(scene.lights.size()); ++j) {
        Light& light = scene.lights[std::size_t(j)];
        ImGui::PushID(1000 + j);
        lighting |= ImGui::Checkbox("##on", &light.enabled);
        ImGui::SameLine();
        const std::string header = std::to_string(j + 1) + ". " + light.name + "  (" +
                                   tr(std::string("light.") + std::string(lightTypeName(light))) + ")###light";
        const bool open = ImGui::TreeNodeEx(header.c_str(), j == st.selectedLight ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        if (ImGui::IsItemClicked()) st.selectedLight = j;
        if (open) {
            std::string name = light.name;
            if (ImGui::InputText(tr("editor.name"), &name) && !name.empty()) light.name = name;
            bool changed = false;
            lightEditor(ctx, light, changed);
            lighting |= changed;
            if (ImGui::Button(tr("editor.remove_light"))) remove = j;
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove >= 0) {
        scene.lights.erase(scene.lights.begin() + remove);
        st.selectedLight = std::clamp(st.selectedLight, 0, std::max(0, int(scene.lights.size()) - 1));
        st.step = 0;
        lighting = true;
    }
    return lighting;
}

/// The camera's position, target and field of view. Returns whether the geometry changed.
bool cameraSection(LabState& st, const Translator& tr) {
    if (!ImGui::CollapsingHeader(tr("editor.camera"))) return false;
    Camera& camera = st.scene.camera;
    bool geometry = false;
    geometry |= editVec3(tr("editor.camera_position"), camera.position);
    geometry |= editVec3(tr("editor.camera_target"), camera.target);
    geometry |= editDouble(tr("editor.fov"), camera.fovDeg, 1, 120, "%.1f°");
    if (ImGui::Button(tr("editor.reset_camera"))) resetCamera(st);
    return geometry;
}
}  // namespace

std::optional<std::string> drawSceneEditor(LabState& st, ViewState& view, const Services& ctx) {
    ImGui::BeginChild("##editor");
    ImGui::PushItemWidth(-labelRoom(ctx.tr));
    const std::optional<std::string> open = fileSection(st, view, ctx.tr);
    bool lighting = modelSection(st, ctx.tr);
    lighting |= materialsSection(st.scene, ctx.tr);
    lighting |= lightsSection(st, view, ctx);
    const bool geometry = cameraSection(st, ctx.tr);
    ImGui::PopItemWidth();
    ImGui::EndChild();
    if (geometry) {
        // A target at the camera's position would leave no viewing direction.
        Camera& camera = st.scene.camera;
        if (!tryNormalize(camera.target - camera.position)) camera.target = camera.position + Vec3(0, 0, -1);
        st.revisions.geometryChanged();
    } else if (lighting) {
        st.revisions.lightingChanged();
    }
    return open;
}

}  // namespace lightlab::lab::ui
