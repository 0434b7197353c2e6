// 3D view overlays for area lights (docs/lab.md#goniometric-and-area-lights): the sample points the explained path uses on each area light for the
// selected pin (core's areaLightSamplePoints: exactly the y_k and w_k the diffuse or specular sum
// runs over), and the goniometric light's photometric solid as a wireframe around the light.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/ui/draw_helpers.hpp"
#include "app/ui/photometry_panels.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/views/inspection.hpp"
#include "lightlab/photometry/polar_plot.hpp"

namespace lightlab::lab::ui {

namespace {

/// World length that looks the same size anywhere: a share of the visible height at p.
double worldSizeAt(const Camera& camera, const Point3& p, double share) {
    if (camera.projection == Projection::Orthographic) return share * camera.orthoHeight;
    const double depth = std::max(1e-3, glm::dot(p - camera.position, camera.forward()));
    return share * 2.0 * depth * std::tan(camera.fovDeg * std::numbers::pi / 360.0);
}

/// The photometric solid r(ω) = I(ω) ω scaled so that the peak reaches 0.22 of the visible height.
int drawSolidWireframe(ImDrawList* dl, const AppContext& ctx, const GoniometricLight& light, ImU32 colour) {
    const Camera& camera = ctx.state.scene.camera;
    const DistributionMesh mesh = distributionMesh(light.table, 18, 36);
    if (!(mesh.maxIntensity > 0)) return 0;
    const double scale = worldSizeAt(camera, light.position, 0.22) / mesh.maxIntensity;
    std::vector<std::optional<ImVec2>> screen(mesh.points.size());
    for (std::size_t k = 0; k < mesh.points.size(); ++k)
        screen[k] =
            projectToScreen(camera, light.position + lightFrameToWorld(light, mesh.points[k]) * scale, ctx.view);
    int drawn = 0;
    auto segment = [&](int a, int b) {
        const auto& p = screen[std::size_t(a)];
        const auto& q = screen[std::size_t(b)];
        if (!p || !q || mesh.intensity[std::size_t(a)] + mesh.intensity[std::size_t(b)] <= 0) return;
        dl->AddLine(*p, *q, colour, 1.0f);
        ++drawn;
    };
    for (int i = 1; i < mesh.thetaSteps; ++i)
        for (int j = 0; j < mesh.phiSteps; ++j) segment(mesh.index(i, j), mesh.index(i, j + 1));
    for (int j = 0; j < mesh.phiSteps; j += 3)
        for (int i = 0; i < mesh.thetaSteps; ++i) segment(mesh.index(i, j), mesh.index(i + 1, j));
    return drawn;
}

}  // namespace

void drawPhotometryOverlays(ImDrawList* dl, AppContext& ctx) {
    const Scene& scene = ctx.state.scene;
    PhotometryUi& ui = ctx.photometry;
    ui.solidLinesDrawn = 0;
    ui.samplePointsDrawn = 0;

    // The solid around the light the Light tab shows, while that tab is open.
    if (ui.solidInView && ctx.bottomTab == BottomTab::Light) {
        const int g = shownGoniometricLight(scene, ctx.state.selectedLight);
        if (g >= 0 && scene.lights[std::size_t(g)].enabled)
            ui.solidLinesDrawn = drawSolidWireframe(
                dl, ctx, std::get<GoniometricLight>(scene.lights[std::size_t(g)].source), IM_COL32(255, 210, 120, 120));
    }

    // The selected pin's samples on every area light.
    const Pin* pin = ctx.state.selected();
    if (!pin || !pin->hit.hit()) return;
    const auto checks = areaSampleChecks(scene, *pin);
    if (checks.empty()) return;
    const auto x = projectToScreen(scene.camera, pin->hit.position, ctx.view);
    const Vec3 n = normalizeOr(pin->hit.normal, Vec3(0, 0, 1));
    for (const auto& c : checks) {
        const Light& light = scene.lights[std::size_t(c.light)];
        const ImU32 colour = lightGizmoColor(light);
        double largest = 0;
        for (const auto& s : c.samples) largest = std::max(largest, s.diffuseWeight(n));
        // Rays from x to the samples of the selected light (or of the only one), faint: they are the l_k.
        const bool rays = c.light == ctx.state.selectedLight || checks.size() == 1;
        for (const auto& s : c.samples) {
            const auto at = projectToScreen(scene.camera, s.y, ctx.view);
            if (!at) continue;
            ++ui.samplePointsDrawn;
            const double w = s.diffuseWeight(n);
            if (s.status != AreaSampleStatus::Emits) {
                // Adds nothing: the back of a one-sided light, or a cone direction that misses the disk.
                const ImU32 red = IM_COL32(255, 90, 80, 230);
                dl->AddLine(ImVec2(at->x - 3, at->y - 3), ImVec2(at->x + 3, at->y + 3), red, 1.5f);
                dl->AddLine(ImVec2(at->x - 3, at->y + 3), ImVec2(at->x + 3, at->y - 3), red, 1.5f);
                continue;
            }
            if (rays && x && c.samples.size() <= 256)
                dl->AddLine(*x, *at, IM_COL32(255, 200, 90, w > 0 ? 50 : 22), 1.0f);
            if (w > 0) {
                // The disc's area grows with the sample's share w_k max(0, n·l_k) of the diffuse estimate.
                const float r = 1.8f + 3.2f * float(std::sqrt(w / std::max(largest, 1e-300)));
                dl->AddCircleFilled(*at, r + 1.2f, IM_COL32(0, 0, 0, 200));
                dl->AddCircleFilled(*at, r, colour);
            } else {
                dl->AddCircle(*at, 2.5f, IM_COL32(150, 150, 150, 230), 8, 1.2f);  // below x's horizon: n·l ≤ 0
            }
        }
    }
}

}  // namespace lightlab::lab::ui
