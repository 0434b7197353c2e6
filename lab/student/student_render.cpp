// Student images (renderWithStudent, `--impl student`) and the inspector's comparison (compareAtPoint).
#include <iostream>

#include "lightlab/display.hpp"
#include "lightlab/parallel.hpp"
#include "student_pipeline.hpp"

namespace lightlab::student {

namespace {

/// A student colour that is NaN or infinite is shown loudly, not as a silent black pixel.
const Color kNonFiniteColor{1, 0, 1};

Color termOfShade(const StudentShade& s, Term term) {
    switch (term) {
        case Term::Ambient: return s.ambient;
        case Term::Diffuse: return s.diffuse;
        case Term::Specular: return s.specular;
        case Term::Total: return s.total;
    }
    return s.total;
}

/// `markNonFinite`: replace NaN and infinite colours by magenta (for images); else keep them (for the
/// heat map, which counts them).
/// A scene with spectra is shaded on its geometric twin with the integrated colours (student_spectral.hpp).
const Scene& shadedScene(const Scene& scene, const SpectralPlan& spectral) {
    return spectral.active ? spectral.geometric : scene;
}

void shadeBufferStudent(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out, IssueLog& log,
                        bool markNonFinite = true) {
    const SpectralPlan spectral = planSpectral(scene, log);
    const Scene& shaded = shadedScene(scene, spectral);
    const std::vector<LightPlan> plans = planLights(shaded);
    out.assign(hits.pixels.size(), scene.background);
    parallelFor(hits.pixels.size(), 2048, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const PixelHit& px = hits.pixels[i];
            if (!px.hit()) continue;
            const SurfacePointT<double> point{px.position, px.normal, shaded.objects[std::size_t(px.object)].material};
            Color c = termOfShade(evaluateWithStudent(shaded, plans, point, log, nullptr, &spectral, px.object), term);
            if (!isFinite(c)) {
                log.nonFinitePixel();
                if (markNonFinite) c = kNonFiniteColor;
            }
            out[i] = c;
        }
    });
}

/// The point with the twin's material where the scene has spectra, and its object.
std::pair<SurfacePointT<double>, int> shadedPoint(const Scene& scene, const SpectralPlan& spectral,
                                                  const SurfacePointT<double>& point, int object) {
    if (!spectral.active) return {point, object};
    if (object < 0) object = objectWithMaterial(scene, point.material);
    SurfacePointT<double> p = point;
    if (object >= 0) p.material = spectral.geometric.objects[std::size_t(object)].material;
    return {p, object};
}

}  // namespace

StudentShade shadeWithStudent(const Scene& scene, const SurfacePointT<double>& point) {
    IssueLog log;
    const SpectralPlan spectral = planSpectral(scene, log);
    const auto [p, object] = shadedPoint(scene, spectral, point, -1);
    const Scene& shaded = object >= 0 ? shadedScene(scene, spectral) : scene;
    return evaluateWithStudent(shaded, planLights(shaded), p, log, nullptr, &spectral, object);
}

StudentRender renderWithStudent(const Scene& scene, const HitBuffer& hits, Term term) {
    StudentRender render;
    IssueLog log;
    render.image.width = hits.width;
    render.image.height = hits.height;
    shadeBufferStudent(scene, hits, term, render.image.linear, log);
    render.image.rgba8 = toRgba8(scene, hits, render.image.linear, term);
    render.issues = log.summary();
    render.missing = missingExercises();
    return render;
}

void registerStudentShader(bool printSummary) {
    registerPixelShader(ShadingImpl::Student, [printSummary](const Scene& scene, const HitBuffer& hits, Term term,
                                                             std::vector<Color>& out) {
        IssueLog log;
        if (printSummary) {
            const std::string banner = missingExercisesBanner();
            std::cerr << (banner.empty()
                              ? "Student mode: every exercise is implemented; no core function is used for the model.\n"
                              : banner + "\n");
        }
        shadeBufferStudent(scene, hits, term, out, log);
        if (printSummary)
            for (const std::string& line : log.summary().lines) std::cerr << "Student mode: " << line << "\n";
    });
}

PointComparison compareAtPoint(const Scene& scene, const SurfacePointT<double>& point) {
    return compareAtPoint(scene, point, -1);
}

PointComparison compareAtPoint(const Scene& scene, const SurfacePointT<double>& point, int object) {
    PointComparison comparison;
    IssueLog log;
    const SpectralPlan spectral = planSpectral(scene, log);
    const auto [p, shadedObject] = shadedPoint(scene, spectral, point, object);
    const Scene& shaded = shadedObject >= 0 ? shadedScene(scene, spectral) : scene;
    comparison.reference = spectral.active && shadedObject >= 0
                               ? spectralReference(spectral, p, shadedObject, scene.display)
                               : shadeExplained(scene, point);
    Trace trace{&comparison.values, &comparison.reference};
    evaluateWithStudent(shaded, planLights(shaded), p, log, &trace, &spectral, shadedObject);
    for (std::size_t i = 0; i < comparison.values.size(); ++i)
        if (comparison.values[i].differs) {
            comparison.firstDifference = int(i);
            break;
        }
    comparison.missingExercises = missingExercises();
    comparison.issues = log.summary();
    return comparison;
}

std::optional<PointComparison> compareAtPixel(const Scene& scene, const HitBuffer& hits, int px, int py) {
    if (px < 0 || py < 0 || px >= hits.width || py >= hits.height) return std::nullopt;
    const PixelHit& hit = hits.at(px, py);
    if (!hit.hit()) return std::nullopt;
    return compareAtPoint(scene, {hit.position, hit.normal, scene.objects[std::size_t(hit.object)].material},
                          hit.object);
}

HeatMap renderDifferenceHeatMap(const Scene& scene, const HitBuffer& hits, Term term) {
    return checkImage(scene, hits, term).heat;
}

ImageCheck checkImage(const Scene& scene, const HitBuffer& hits, Term term) {
    IssueLog log;
    std::vector<Color> student, reference;
    shadeBufferStudent(scene, hits, term, student, log, false);
    shadeBufferExplained(scene, hits, term, reference);
    ImageCheck check;
    check.heat = differenceHeatMap(hits, student, reference);
    check.issues = log.summary();
    check.missing = missingExercises();
    return check;
}

}  // namespace lightlab::student
