#include "lightlab/hit_buffer.hpp"

#include <algorithm>

#include "lightlab/parallel.hpp"

namespace lightlab {

std::size_t HitBuffer::coveredPixels() const {
    return std::size_t(std::count_if(pixels.begin(), pixels.end(), [](const PixelHit& p) { return p.hit(); }));
}

PixelHit traceRay(const Scene& scene, const Ray& ray) {
    PixelHit best;
    double bestT = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (auto hit = intersect(scene.objects[i].shape, ray)) {
            if (hit->t < bestT) {
                bestT = hit->t;
                best.position = hit->position;
                best.normal = hit->normal;
                best.object = std::int32_t(i);
            }
        }
    }
    return best;
}

PixelHit tracePixel(const Scene& scene, int px, int py, int width, int height) {
    return traceRay(scene, scene.camera.rayThroughPixel(px + 0.5, py + 0.5, width, height));
}

HitBuffer traceHitBuffer(const Scene& scene, int width, int height) {
    HitBuffer buffer;
    buffer.width = width;
    buffer.height = height;
    buffer.pixels.resize(std::size_t(width) * std::size_t(height));
    parallelFor(std::size_t(height), 8, [&](std::size_t y0, std::size_t y1) {
        for (std::size_t y = y0; y < y1; ++y)
            for (int x = 0; x < width; ++x)
                buffer.pixels[y * std::size_t(width) + std::size_t(x)] = tracePixel(scene, x, int(y), width, height);
    });
    return buffer;
}

}  // namespace lightlab
