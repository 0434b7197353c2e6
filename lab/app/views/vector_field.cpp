#include "app/views/vector_field.hpp"

#include <algorithm>
#include <numbers>

#include "lightlab/hit_buffer.hpp"

namespace lightlab::lab {

VectorField sampleVectorField(const Scene& scene, int light, int columns, int rows) {
    VectorField f;
    f.columns = std::clamp(columns, 1, 40);
    f.rows = std::clamp(rows, 1, 40);
    if (light < 0 || light >= int(scene.lights.size()) || scene.width <= 0 || scene.height <= 0) return f;
    f.light = light;
    for (int j = 0; j < f.rows; ++j) {
        for (int i = 0; i < f.columns; ++i) {
            // The centres of equal cells, so the grid keeps a margin to the image's edges.
            const int px = std::min(scene.width - 1, int((i + 0.5) * scene.width / f.columns));
            const int py = std::min(scene.height - 1, int((j + 0.5) * scene.height / f.rows));
            const PixelHit hit = tracePixel(scene, px, py, scene.width, scene.height);
            if (!hit.hit()) continue;
            FieldPoint p;
            p.px = px;
            p.py = py;
            p.x = hit.position;
            p.n = hit.normal;
            p.e = eyeDirection<double>(scene.camera, hit.position);
            const Material& material = scene.objects[std::size_t(hit.object)].material;
            const LightTermsT<double> t = shadeOneLight<double>(scene, light, p.x, p.n, p.e, material);
            p.l = t.l;
            p.r = t.r;
            p.h = t.h;
            p.front = t.nDotL > 0;
            f.points.push_back(p);
        }
    }
    return f;
}

double largestHalfVectorSpreadDeg(const VectorField& f) {
    double largest = 0;
    for (std::size_t a = 0; a < f.points.size(); ++a)
        for (std::size_t b = a + 1; b < f.points.size(); ++b)
            largest = std::max(largest, angleBetween(f.points[a].h, f.points[b].h));
    return largest * 180.0 / std::numbers::pi;
}

}  // namespace lightlab::lab
