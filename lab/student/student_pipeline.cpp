// The lecture's model (E16) with each step taken from the student's exercise when it is
// implemented, else from core:
//   per light j: l_j, d_j, attenuation_j (ex07), spot_j (ex08) or table_j (ex09), f_j;
//                r_j (ex03), h_j (ex05), diffuse_j (ex01, area lights ex13), specular_j (ex04 / ex06)
//   ambient r_d ∘ I_a (ex02 with I = 0), total (ex10, else the sum), displayed (ex11 for preserve-hue)
// Each step uses the student's own earlier values, as a student image does, so that the first value
// that differs from core's is where the student's code departs from the lecture.
#include "student_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

#include "lightlab/display.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/photometry/area_sampling.hpp"
#include "lightlab/render.hpp"

namespace lightlab::student {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

/// Why core's value is shown for a light the exercise does not cover (the row's note).
constexpr const char* kTableNotForExercise =
    "ex09 does not cover this table (not bilinear, or not a type-C table with phi 0..360): core's value";
constexpr const char* kAreaNotForExercise =
    "ex13 does not cover this light (not a rectangle sampled on a stratified grid): core's value";

bool sameWithinFloat(double a, double b) { return std::abs(a - b) <= 1e-5 + 2e-4 * std::abs(b); }

std::array<double, 3> triple(const Vec3& v) { return {v.x, v.y, v.z}; }
std::array<double, 3> triple(const Color& c) { return {c.r, c.g, c.b}; }
std::array<double, 3> triple(double v) { return {v, 0, 0}; }

/// One row of the inspector's comparison: the student's value (or core's, when the exercise is
/// missing or failed here) next to core's.
template <class T>
void record(Trace* trace, std::string label, std::string quantity, Exercise exercise, int lightIndex, bool fromStudent,
            const T& student, const T& reference, const char* whyCore = nullptr) {
    if (!trace || !trace->values) return;
    ComparedValue v;
    v.label = std::move(label);
    v.quantity = std::move(quantity);
    v.exercise = idOf(exercise);
    v.lightIndex = lightIndex;
    v.components = std::is_same_v<T, double> ? 1 : 3;
    v.student = triple(student);
    v.reference = triple(reference);
    v.implemented = fromStudent;
    bool finiteValue = true;
    for (int i = 0; i < v.components; ++i) {
        finiteValue = finiteValue && std::isfinite(v.student[std::size_t(i)]);
        if (!sameWithinFloat(v.student[std::size_t(i)], v.reference[std::size_t(i)])) v.differs = true;
    }
    if (!finiteValue)
        v.note = "NaN or infinite";
    else if (!fromStudent && whyCore)
        v.note = whyCore;
    else if (!fromStudent)
        v.note =
            isImplemented(exercise) ? "the exercise failed here: core's value" : "not implemented yet: core's value";
    trace->values->push_back(std::move(v));
}

/// Whether the table keeps ex09's contract: bilinear, θ ascending with ≥ 2 entries, φ one entry or 0 .. 360.
bool tableFitsExercise(const GoniometricTable& t) {
    if (t.interpolation != TableInterpolation::Bilinear || t.thetaDeg.size() < 2 || t.phiDeg.empty()) return false;
    if (t.values.size() != t.thetaDeg.size() * t.phiDeg.size()) return false;
    return t.phiDeg.size() == 1 || (t.phiDeg.front() == 0 && t.phiDeg.back() == 360);
}

exercise::RectangleLight rectangleOf(const AreaLight& light) {
    exercise::RectangleLight r;
    r.center = toFloat(light.center);
    r.edgeU = toFloat(light.edgeU);
    r.edgeV = toFloat(light.edgeV);
    r.radiance = toFloat(light.radiance);
    r.twoSided = light.twoSided;
    return r;
}

/// Core's sample pattern of a rectangle as ex13's jitter: each sample point y = x + l d is mapped back
/// to (u, v) with y = center + (u − 1/2) edgeU + (v − 1/2) edgeV. Empty when the samples are not one
/// per stratum in the order ex13 uses (another estimator or shape).
std::vector<float> jitterOfCoreSamples(const AreaLight& light, int k, const Vec3& x) {
    const std::vector<IncidentT<double>> samples = sampleIncidents<double>(light, x);
    if (samples.size() != std::size_t(k) * std::size_t(k)) return {};
    const Vec3 U = light.edgeU, V = light.edgeV;
    const double uu = glm::dot(U, U), uv = glm::dot(U, V), vv = glm::dot(V, V), det = uu * vv - uv * uv;
    if (!(std::abs(det) > 1e-12 * uu * vv)) return {};
    std::vector<float> jitter;
    for (std::size_t s = 0; s < samples.size(); ++s) {
        const Vec3 offset = x + samples[s].l * samples[s].distance - light.center;
        const double a = glm::dot(offset, U), b = glm::dot(offset, V);
        const double u = (vv * a - uv * b) / det + 0.5, v = (uu * b - uv * a) / det + 0.5;
        const double ju = u * k - double(s / std::size_t(k)), jv = v * k - double(s % std::size_t(k));
        if (ju < -1e-6 || ju > 1 + 1e-6 || jv < -1e-6 || jv > 1 + 1e-6) return {};
        jitter.push_back(float(std::clamp(ju, 0.0, 1.0)));
        jitter.push_back(float(std::clamp(jv, 0.0, 1.0)));
    }
    return jitter;
}

/// What one point-like light delivers at the point: the student's l, distance, attenuation, spot or
/// table factor and f where implemented, with rows for the inspector.
struct Incoming {
    bool reaches = false;  ///< false: the light sits on the point (no direction)
    Vec3 l{0, 0, 1};
    Color delivered;
};

Incoming incomingLight(const Scene& scene, const LightPlan& plan, int j, const Vec3& x, IssueLog& log, Trace* trace) {
    const Light& light = scene.lights[std::size_t(j)];
    const LightTermsT<double>* ref = trace && trace->reference ? &trace->reference->lights[std::size_t(j)] : nullptr;
    const std::string prefix =
        ref ? "lights[" + std::to_string(j) + "] '" + light.name + "': " : std::string();  // rows only
    Incoming result;
    auto pointPart = [&](const Point3& position, const Color& intensity, const Attenuation& attenuation,
                         const IncidentT<double>& core) {
        // ex07: l, distance, attenuation, f = I · attenuation.
        exercise::Attenuation a;
        a.constant = float(attenuation.constant);
        a.linear = float(attenuation.linear);
        a.quadratic = float(attenuation.quadratic);
        const auto student = attempt(Exercise::PointLight, log, [&] {
            return exercise::pointLightIncident(toFloat(position), toFloat(intensity), a, toFloat(x));
        });
        IncidentT<double> in = core;
        if (student) {
            in.l = toVec3(student->l);
            in.distance = student->distance;
            in.attenuation = student->attenuation;
            in.delivered = toColor(student->delivered);
        } else {
            in.delivered = intensity * core.attenuation;  // what core delivers before a spot's factor
        }
        if (ref) {
            record(trace, prefix + "l", "l", Exercise::PointLight, j, bool(student), in.l, ref->l);
            record(trace, prefix + "distance", "distance", Exercise::PointLight, j, bool(student), in.distance,
                   ref->distance);
            record(trace, prefix + "attenuation", "attenuation", Exercise::PointLight, j, bool(student), in.attenuation,
                   ref->attenuation);
        }
        return std::pair{in, bool(student)};
    };
    std::visit(Overloaded{
                   [&](const PointLight& p) {
                       const IncidentT<double> core = incidentAt(p, x);
                       const auto [in, student] = pointPart(p.position, p.intensity, p.attenuation, core);
                       result.reaches = core.skipped != SkipReason::LightAtSurfacePoint;
                       result.l = in.l;
                       result.delivered = in.delivered;
                       if (ref)
                           record(trace, prefix + "delivered f", "delivered", Exercise::PointLight, j, student,
                                  in.delivered, ref->delivered);
                   },
                   [&](const SpotLight& s) {
                       const IncidentT<double> core = incidentAt(s, x);
                       const auto [in, student] = pointPart(s.position, s.intensity, s.attenuation, core);
                       result.reaches = core.skipped != SkipReason::LightAtSurfacePoint;
                       result.l = in.l;
                       // ex08: the spot factor for the student's l.
                       const auto spot = attempt(Exercise::SpotFactor, log, [&] {
                           return exercise::spotFactor(toFloat(s.axis), toFloat(in.l), float(s.cutoffDeg),
                                                       float(s.exponent));
                       });
                       const double factor = spot ? double(*spot) : core.emission;
                       result.delivered = in.delivered * factor;
                       if (ref) {
                           record(trace, prefix + "spot factor", "spot", Exercise::SpotFactor, j, bool(spot), factor,
                                  ref->spot);
                           record(trace, prefix + "delivered f", "delivered",
                                  spot ? Exercise::SpotFactor : Exercise::PointLight, j, student || bool(spot),
                                  result.delivered, ref->delivered);
                       }
                   },
                   [&](const DirectionalLight& d) {
                       const IncidentT<double> core = incidentAt(d, x);
                       result.reaches = true;
                       result.l = core.l;
                       result.delivered = core.delivered;
                   },
                   [&](const GoniometricLight& g) {
                       const IncidentT<double> core = incidentAt(g, x);
                       result.reaches = core.skipped != SkipReason::LightAtSurfacePoint;
                       result.l = core.l;
                       std::optional<float> value;
                       if (plan.tableExercise && result.reaches) {
                           const EmissionAngles angles = emissionAngles(g, core.l);
                           value = attempt(Exercise::TableLookup, log, [&] {
                               return exercise::tableLookup(plan.table, float(angles.thetaDeg), float(angles.phiDeg));
                           });
                       }
                       const double factor = value ? double(*value) : core.emission;
                       result.delivered = g.intensity * (core.attenuation * factor);
                       if (ref) {
                           const char* why = plan.tableExercise ? nullptr : kTableNotForExercise;
                           record(trace, prefix + "table value", "table", Exercise::TableLookup, j, bool(value), factor,
                                  ref->spot, why);
                           record(trace, prefix + "delivered f", "delivered", Exercise::TableLookup, j, bool(value),
                                  result.delivered, ref->delivered, why);
                       }
                   },
                   [&](const AreaLight&) {},
               },
               light.source);
    return result;
}

}  // namespace

std::vector<LightPlan> planLights(const Scene& scene) {
    std::vector<LightPlan> plans(scene.lights.size());
    for (std::size_t j = 0; j < scene.lights.size(); ++j) {
        LightPlan& plan = plans[j];
        if (const auto* g = std::get_if<GoniometricLight>(&scene.lights[j].source); g && tableFitsExercise(g->table)) {
            // ex09 reads the table at core's own angles (emissionAngles), so only the table's form decides.
            plan.tableExercise = true;
            for (double t : g->table.thetaDeg) plan.table.thetaDeg.push_back(float(t));
            for (double p : g->table.phiDeg) plan.table.phiDeg.push_back(float(p));
            for (double v : g->table.values) plan.table.values.push_back(float(v));
        }
        if (const auto* a = std::get_if<AreaLight>(&scene.lights[j].source)) {
            // ex13 is a stratified rectangle: use it where core's estimate of this light is exactly that,
            // with core's own pattern as its jitter, checked at two points in front of the light.
            const int k = std::max(1, int(std::ceil(std::sqrt(double(std::max(1, a->samples))) - 1e-9)));
            const Vec3 front = normalizeOr(glm::cross(a->edgeU, a->edgeV), Vec3(0, 0, 1));
            const double size = glm::length(a->edgeU) + glm::length(a->edgeV) + 1;
            const Vec3 sideways = anyPerpendicular(front) * (0.3 * size);
            const Vec3 x1 = a->center + size * front, x2 = x1 + sideways, n = -front;
            std::vector<float> jitter = jitterOfCoreSamples(*a, k, x1);
            const std::vector<double> jitterValues(jitter.begin(), jitter.end());
            Scene probe;
            probe.model = LightingModel::Lambert;
            probe.lights.push_back(scene.lights[j]);
            probe.lights.back().enabled = true;
            Material white;
            white.diffuse = Color(1, 1, 1);
            int c = 0;  // the brightest channel, to divide by
            for (int i = 1; i < 3; ++i)
                if (a->radiance[i] > a->radiance[c]) c = i;
            bool same = !jitter.empty() && a->radiance[c] > 0;
            for (const Vec3& x : {x1, x2}) {
                if (!same) break;
                const double core = shadeOneLight<double>(probe, 0, x, n, n, white).diffuse[c] / a->radiance[c];
                const double contract = estimateProjectedSolidAngle(stratifiedSamples(*a, x, k, jitterValues), n);
                same = contract > 0 && std::abs(core - contract) <= 1e-6 * contract;
            }
            plan.areaExercise = same;
            plan.areaStrata = k;
            plan.areaJitter = std::move(jitter);
        }
    }
    return plans;
}

StudentShade evaluateWithStudent(const Scene& scene, const std::vector<LightPlan>& plans,
                                 const SurfacePointT<double>& point, IssueLog& log, Trace* trace,
                                 const SpectralPlan* spectral, int object) {
    const Material& m = point.material;
    const Vec3 n = normalizeOr(point.n, Vec3(0, 0, 1));
    const Vec3 x = point.x;
    const Vec3 e = eyeDirection<double>(scene.camera, x);
    const ShadeResult* ref = trace ? trace->reference : nullptr;
    const exercise::Vec3 nf = toFloat(n), ef = toFloat(e);
    const float shininess = float(m.shininess);
    StudentShade shade;
    const exercise::Model model = scene.model == LightingModel::Lambert ? exercise::Model::Lambert
                                  : scene.model == LightingModel::Phong ? exercise::Model::Phong
                                                                        : exercise::Model::BlinnPhong;

    // A scene with spectra (E34): light j's terms with r_d = D_jm and r_s = S_jm, the ambient term with
    // r_d = A_m, from ex14 (student_spectral.hpp); the total is ex10 per light, since r_d differs by light.
    const bool spectralScene = spectral && spectral->active && object >= 0;
    auto materialFor = [&](int j) {
        Material mj = m;
        if (spectralScene) {
            mj.diffuse = spectral->diffuseOf(j, object);
            mj.specular = spectral->specularOf(j, object);
        }
        return mj;
    };
    Color spectralTotal;
    bool spectralTotalFromStudent = true;
    if (spectralScene && ref)
        record(trace, "ambient colour A of r_d I_a(λ)", "spectral_colour", Exercise::SpectralColour, -1,
               spectral->fromStudent, spectral->ambient[std::size_t(object)], spectral->core->ambient(object));

    std::vector<exercise::LightAtPoint> forFullModel;
    Color areaTotal;
    for (int j = 0; j < int(scene.lights.size()); ++j) {
        const Light& light = scene.lights[std::size_t(j)];
        if (!light.enabled) continue;
        const LightTermsT<double>* refLight = ref ? &ref->lights[std::size_t(j)] : nullptr;
        const std::string prefix =
            refLight ? "lights[" + std::to_string(j) + "] '" + light.name + "': " : std::string();
        const Material mj = materialFor(j);
        if (spectralScene && refLight) {
            const std::size_t k = spectral->index(j, object);
            record(trace, prefix + "colour D of r_d I(λ)", "spectral_colour", Exercise::SpectralColour, j,
                   spectral->fromStudent, spectral->diffuse[k], spectral->core->diffuse(j, object));
            record(trace, prefix + "colour S of r_s I(λ)", "spectral_colour", Exercise::SpectralColour, j,
                   spectral->fromStudent, spectral->specular[k], spectral->core->specular(j, object));
        }
        if (const auto* area = std::get_if<AreaLight>(&light.source)) {
            // Area light: core's sampled specular; the diffuse from ex13 where it applies.
            const LightTermsT<double> core = shadeOneLight<double>(scene, j, x, n, e, mj);
            std::optional<exercise::Color> diffuse;
            if (plans[std::size_t(j)].areaExercise)
                diffuse = attempt(Exercise::AreaLight, log, [&] {
                    const LightPlan& plan = plans[std::size_t(j)];
                    return exercise::areaLightDiffuse(rectangleOf(*area), plan.areaStrata, plan.areaJitter, toFloat(x),
                                                      nf, toFloat(mj.diffuse));
                });
            const Color d = diffuse ? toColor(*diffuse) : core.diffuse;
            if (refLight)
                record(trace, prefix + "diffuse", "diffuse", Exercise::AreaLight, j, bool(diffuse), d,
                       refLight->diffuse, plans[std::size_t(j)].areaExercise ? nullptr : kAreaNotForExercise);
            shade.diffuse += d;
            shade.specular += core.specular;
            areaTotal += d + core.specular;
            continue;
        }
        const Incoming in = incomingLight(scene, plans[std::size_t(j)], j, x, log, trace);
        if (!in.reaches) continue;
        const exercise::Vec3 lf = toFloat(in.l);
        const exercise::Color ff = toFloat(in.delivered);
        forFullModel.push_back({lf, ff});
        if (spectralScene) {
            exercise::Material own;
            own.diffuse = toFloat(mj.diffuse);
            own.specular = toFloat(mj.specular);
            own.shininess = shininess;
            const auto part = attempt(Exercise::FullModel, log, [&] {
                return exercise::shadeAllLights(nf, ef, own, model, exercise::Color(0.0f), {{lf, ff}});
            });
            if (part)
                spectralTotal += toColor(*part);
            else
                spectralTotalFromStudent = false;
        }

        // r (ex03) and h (ex05): shown in the inspector; the terms below compute their own.
        const auto r = attempt(Exercise::Reflection, log, [&] { return exercise::reflectionVector(nf, lf); });
        const auto h = attempt(Exercise::HalfVector, log, [&] { return exercise::halfVector(lf, ef, nf); });
        if (refLight) {
            record(trace, prefix + "r", "r", Exercise::Reflection, j, bool(r),
                   r ? toVec3(*r) : reflectAboutNormal(n, in.l), refLight->r);
            record(trace, prefix + "h", "h", Exercise::HalfVector, j, bool(h),
                   h ? toVec3(*h) : lightlab::halfVector(in.l, e, n), refLight->h);
        }
        // diffuse_j (ex01).
        const auto diffuse =
            attempt(Exercise::Lambert, log, [&] { return exercise::lambertDiffuse(nf, lf, toFloat(mj.diffuse), ff); });
        const Color d = diffuse ? toColor(*diffuse) : in.delivered * mj.diffuse * lambertFactor(glm::dot(n, in.l));
        if (refLight)
            record(trace, prefix + "diffuse", "diffuse", Exercise::Lambert, j, bool(diffuse), d, refLight->diffuse);
        shade.diffuse += d;
        // specular_j (ex04 or ex06).
        if (scene.model != LightingModel::Lambert) {
            const bool phong = scene.model == LightingModel::Phong;
            const Exercise which = phong ? Exercise::Phong : Exercise::BlinnPhong;
            const auto specular = attempt(which, log, [&] {
                return phong ? exercise::phongSpecular(nf, lf, ef, toFloat(mj.specular), ff, shininess)
                             : exercise::blinnPhongSpecular(nf, lf, ef, toFloat(mj.specular), ff, shininess);
            });
            Color s;
            if (specular) {
                s = toColor(*specular);
            } else {
                const double nDotL = glm::dot(n, in.l);
                const double factor =
                    phong ? phongSpecularFactor(nDotL, reflectAboutNormal(n, in.l), e, m.shininess)
                          : blinnPhongSpecularFactor(nDotL, n, lightlab::halfVector(in.l, e, n), m.shininess);
                s = in.delivered * mj.specular * factor;
            }
            if (refLight)
                record(trace, prefix + "specular", "specular", which, j, bool(specular), s, refLight->specular);
            shade.specular += s;
        }
    }

    // Ambient r_d ∘ I_a: ex02 with a light that delivers nothing (with spectra r_d = A_m).
    const Color ambientColour = spectralScene ? spectral->ambient[std::size_t(object)] : m.diffuse;
    const auto ambient = attempt(Exercise::AmbientDiffuse, log, [&] {
        return exercise::ambientPlusDiffuse(nf, nf, toFloat(ambientColour), toFloat(scene.ambient),
                                            exercise::Color(0.0f));
    });
    shade.ambient = ambient ? toColor(*ambient) : ambientColour * scene.ambient;
    if (ref)
        record(trace, "ambient", "ambient", Exercise::AmbientDiffuse, -1, bool(ambient), shade.ambient, ref->ambient);

    // The total: ex10 over the point-like lights (plus the area lights' terms), else the sum.
    exercise::Material material;
    material.diffuse = toFloat(m.diffuse);
    material.specular = toFloat(m.specular);
    material.shininess = shininess;
    std::optional<Color> full;
    if (spectralScene) {
        material.diffuse = toFloat(ambientColour);
        material.specular = exercise::Color(0.0f);
        const auto ambientPart = attempt(Exercise::FullModel, log, [&] {
            return exercise::shadeAllLights(nf, ef, material, model, toFloat(scene.ambient), {});
        });
        if (ambientPart && spectralTotalFromStudent) full = toColor(*ambientPart) + spectralTotal;
    } else if (const auto all = attempt(Exercise::FullModel, log, [&] {
                   return exercise::shadeAllLights(nf, ef, material, model, toFloat(scene.ambient), forFullModel);
               })) {
        full = toColor(*all);
    }
    shade.total = full ? *full + areaTotal : shade.ambient + shade.diffuse + shade.specular;
    if (ref)
        record(trace, "total (before the display step)", "total", Exercise::FullModel, -1, bool(full), shade.total,
               ref->total);

    // The display step: ex11 for the hue-preserving display; clamping is not an exercise.
    std::optional<exercise::Color> shown;
    if (scene.display == DisplayMode::PreserveHue)
        shown = attempt(Exercise::PreserveHue, log, [&] { return exercise::displayPreserveHue(toFloat(shade.total)); });
    shade.displayed = shown ? toColor(*shown) : applyDisplay(scene.display, shade.total);
    if (ref && scene.display == DisplayMode::PreserveHue)
        record(trace, "displayed", "displayed", Exercise::PreserveHue, -1, bool(shown), shade.displayed,
               ref->displayed);
    return shade;
}

}  // namespace lightlab::student
