#pragma once
/// \file hit_buffer.hpp
/// Per pixel: what the camera sees (the hit point, its normal, which object). Made once per camera
/// and geometry; shading then re-reads it, and any pixel can be explained later.
#include <cstdint>
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab {

struct PixelHit {
    Point3 position{0, 0, 0};  ///< x
    Vec3 normal{0, 0, 1};      ///< n, unit
    std::int32_t object = -1;  ///< index into Scene::objects; -1 = background
    bool hit() const { return object >= 0; }
};

struct HitBuffer {
    int width = 0, height = 0;
    std::vector<PixelHit> pixels;  ///< row-major, (0, 0) top-left
    const PixelHit& at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    std::size_t coveredPixels() const;
};

/// Trace the camera's ray through every pixel (all cores). Rows are split across threads.
HitBuffer traceHitBuffer(const Scene&, int width, int height);
/// One pixel only (for `shade --pixel` and the lab's hover).
PixelHit tracePixel(const Scene&, int px, int py, int width, int height);
/// The closest object the ray meets (t > 1e-9), or a miss: any ray, not only the camera's.
PixelHit traceRay(const Scene&, const Ray&);

}  // namespace lightlab
