#pragma once
/// \file photometry_view.hpp
/// What the lab shows of goniometric and area lights (docs/lab.md#goniometric-and-area-lights), as data: which light the "Light"
/// tab shows, its polar sections and photometric solid (core's polarSection / distributionMesh),
/// the IES file's declared and integrated lumens (core's summarizeFlux / luminousFlux), and for the
/// pinned pixel the very sample points the explained path uses on each area light
/// (areaLightSamplePoints) with core's closed-form diffuse term next to the sampled one.
/// No lighting is computed here: every number comes from core. Drawing is in ui/photometry_panel.cpp
/// and ui/area_samples.cpp.
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/state/lab_state.hpp"
#include "lightlab/photometry/area_sampling.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::lab {

struct AppContext;
struct ValueRow;

/// Luminous flux of a goniometric light's table, cached per file and interpolation.
struct FluxFacts {
    std::string file;               ///< the IES file (as the scene names it), "" for an inline table
    std::string headline;           ///< iesHeadline of the file ("IES LM-63-2002, photometric type C, …")
    double declaredLumens = 0;      ///< lamps × lumens per lamp; 0: absolute photometry or none given
    double integratedLumens = 0;    ///< ∫ I dω of the table as the scene interpolates it (core's luminousFlux)
    double integratedBilinear = 0;  ///< the same, bilinear: what `lightlab check FILE.ies` prints
    double peakCandela = 0;
    std::string error;  ///< why the file could not be summarised (it loaded once, so rare)
};

/// The Light tab's switches and what it drew this frame (window coordinates, for scripts and the dump).
struct PhotometryUi {
    double planeDeg = 0;              ///< C of the first C-plane pair C / C + 180°; the second is C + 90° / C + 270°
    bool solidInView = true;          ///< draw the photometric solid as a wireframe around the light in the 3D view
                                      ///< (while the Light tab is open)
    double yawDeg = 0, pitchDeg = 0;  ///< the solid's own view, relative to the 3D view's camera
    bool dragging = false;
    std::optional<ImVec2> polarCentre;  ///< where the polar plot's origin (the light) was drawn
    float polarRadius = 0;              ///< pixels of maxIntensity
    std::optional<ImVec2> solidCentre;
    int solidLinesDrawn = 0;    ///< line segments of the wireframe in the 3D view this frame
    int samplePointsDrawn = 0;  ///< area-light sample points drawn in the 3D view this frame
    // Cache of the flux (integrating an IES table takes a few milliseconds).
    std::string cacheKey;
    FluxFacts cached;
};

/// The light-frame φ of the C-plane C (LM-63 counts C the other way round: φ = (360° − C) mod 360°,
/// docs/photometry.md, "C-angles"); polarSection(table, φ) draws C on the right, C + 180° on the left.
double lightFramePhiOfCPlane(double cDeg);

/// The goniometric light the Light tab shows: the selected light if it is one, else the first; -1 if none.
int shownGoniometricLight(const Scene&, int selectedLight);
/// The area light the Light tab shows, the same way.
int shownAreaLight(const Scene&, int selectedLight);

/// Declared and integrated lumens of light `index` (a goniometric light), from the cache if it is fresh.
const FluxFacts& fluxFacts(PhotometryUi&, const Scene&, int index);

/// One area light's samples at a surface point, with core's diffuse term three ways.
struct AreaSampleCheck {
    int light = -1;
    AreaEstimator estimator = AreaEstimator::Stratified;  ///< what the samples were drawn with
    std::vector<AreaSample> samples;                      ///< exactly those of the explained path at x
    int emitting = 0, belowHorizon = 0, backOfLight = 0, missed = 0;
    Color diffuseShown;        ///< the diffuse term as the scene computes it (its estimator)
    Color diffuseClosed;       ///< core's diffuse term with the closed form (exact)
    Color diffuseSampled;      ///< core's diffuse term from these samples
    double relativeError = 0;  ///< |sampled − closed| / closed, of the Rec. 709 luminance (0 if closed is 0)
};
/// For each enabled area light of the scene, at the pin's surface point (empty for the background).
std::vector<AreaSampleCheck> areaSampleChecks(const Scene&, const Pin&);
std::optional<AreaSampleCheck> areaSampleCheck(const Scene&, int light, const SurfacePointT<double>&, const Vec3& e);

/// The inspector rows of an area light j (closed form, sampled, error, sample counts), appended to
/// `rows` under the keys lights[j].diffuse_closed_form, .diffuse_sampled, .sampled_relative_error,
/// .sample_estimator, .samples_emitting (value_rows.cpp calls this for each area light).
void appendAreaLightRows(std::vector<ValueRow>& rows, const Scene&, const Pin&, const ShadeResult&, int light,
                         const Translator&);

/// Turn an area light into another shape with the same centre, front side and area (a disk of radius
/// √(A/π); a regular hexagon, counter-clockwise seen from the front; a square), so that the editor can
/// switch shapes without a file. Returns false (and changes nothing) for the shape it already has.
bool setAreaShape(AreaLight&, AreaShape);
/// Scale the light about its centre (edges, radius or vertices) by `factor` > 0.
void scaleAreaLight(AreaLight&, double factor);

/// `photometry` in the state dump: the Light tab's light, planes, sections (every 10th point),
/// solid, flux; the selected pin's area samples; what was drawn where.
nlohmann::ordered_json photometryDump(const AppContext&);

/// The script action {"action": "photometry", "plane_deg": φ, "solid_in_view": bool,
/// "interpolation": "nearest|bilinear|catmull-rom", "light": name or index, "orbit": [yaw, pitch],
/// "area_shape": "rectangle|disk|polygon", "area_scale": factor} (the last two edit the selected area light).
void photometryAction(AppContext&, const nlohmann::json& args);

}  // namespace lightlab::lab
