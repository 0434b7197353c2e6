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
void shadeBufferStudent(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out, IssueLog& log,
                        bool markNonFinite = true) {
    const std::vector<LightPlan> plans = planLights(scene);
    out.assign(hits.pixels.size(), scene.background);
    parallelFor(hits.pixels.size(), 2048, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const PixelHit& px = hits.pixels[i];
            if (!px.hit()) continue;
            const SurfacePointT<double> point{px.position, px.normal, scene.objects[std::size_t(px.object)].material};
            Color c = termOfShade(evaluateWithStudent(scene, plans, point, log), term);
            if (!isFinite(c)) {
                log.nonFinitePixel();
                if (markNonFinite) c = kNonFiniteColor;
            }
            out[i] = c;
        }
    });
}

}  // namespace

StudentShade shadeWithStudent(const Scene& scene, const SurfacePointT<double>& point) {
    IssueLog log;
    return evaluateWithStudent(scene, planLights(scene), point, log);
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
    PointComparison comparison;
    comparison.reference = shadeExplained(scene, point);
    IssueLog log;
    Trace trace{&comparison.values, &comparison.reference};
    evaluateWithStudent(scene, planLights(scene), point, log, &trace);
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
    return compareAtPoint(scene, {hit.position, hit.normal, scene.objects[std::size_t(hit.object)].material});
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
