#pragma once
/// \file camera.hpp
#include "lightlab/lighting_model.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

enum class Projection { Perspective, Orthographic };
std::string_view toString(Projection);

struct Ray {
    Point3 origin;
    Vec3 direction;  ///< unit
};

/// A pinhole (or orthographic) camera. Pixel (0, 0) is the top-left; a pixel's ray passes through
/// its centre (x + 0.5, y + 0.5).
struct Camera {
    Point3 position{0, 0, 8};
    Point3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    double fovDeg = 30;      ///< vertical field of view (perspective)
    double orthoHeight = 4;  ///< visible height in scene units (orthographic)
    Projection projection = Projection::Perspective;
    ViewerMode viewer = ViewerMode::Local;

    Vec3 forward() const;                         ///< unit, from position toward target
    Vec3 backward() const { return -forward(); }  ///< e of an infinite viewer
    Ray rayThroughPixel(double px, double py, int width, int height) const;
    /// Where a world point lands on the image (pixel coordinates); false when behind the camera.
    bool projectToPixel(const Point3& p, int width, int height, double& px, double& py) const;
};

}  // namespace lightlab
