// The plots' rasteriser (canvas.hpp).
#include "canvas.hpp"

#include <algorithm>
#include <cmath>

#include "lightlab/image_io.hpp"

#include <stb_easy_font.h>

namespace lightlab::bench {

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
    rgba_.resize(std::size_t(width) * std::size_t(height) * 4);
    for (std::size_t i = 0; i < rgba_.size(); i += 4) {
        rgba_[i] = background.r;
        rgba_[i + 1] = background.g;
        rgba_[i + 2] = background.b;
        rgba_[i + 3] = 255;
    }
}

void Canvas::blend(int x, int y, Rgb c, double coverage) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || coverage <= 0) return;
    coverage = std::min(coverage, 1.0);
    std::uint8_t* p = &rgba_[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 4];
    p[0] = std::uint8_t(std::lround(p[0] + (c.r - p[0]) * coverage));
    p[1] = std::uint8_t(std::lround(p[1] + (c.g - p[1]) * coverage));
    p[2] = std::uint8_t(std::lround(p[2] + (c.b - p[2]) * coverage));
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb color, double width) {
    const double half = width / 2;
    const int xa = int(std::floor(std::min(x0, x1) - half - 1)), xb = int(std::ceil(std::max(x0, x1) + half + 1));
    const int ya = int(std::floor(std::min(y0, y1) - half - 1)), yb = int(std::ceil(std::max(y0, y1) + half + 1));
    const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    for (int y = std::max(0, ya); y <= std::min(height_ - 1, yb); ++y) {
        for (int x = std::max(0, xa); x <= std::min(width_ - 1, xb); ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const double t = len2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0, 1.0) : 0.0;
            const double ex = px - (x0 + t * dx), ey = py - (y0 + t * dy);
            const double dist = std::sqrt(ex * ex + ey * ey);
            blend(x, y, color, half + 0.5 - dist);
        }
    }
}

void Canvas::dashedLine(double x0, double y0, double x1, double y1, Rgb color, double width, double dash, double gap) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    if (len <= 0) return;
    for (double s = 0; s < len; s += dash + gap) {
        const double e = std::min(len, s + dash);
        line(x0 + (x1 - x0) * s / len, y0 + (y1 - y0) * s / len, x0 + (x1 - x0) * e / len, y0 + (y1 - y0) * e / len,
             color, width);
    }
}

void Canvas::disk(double cx, double cy, double radius, Rgb color) {
    for (int y = int(cy - radius - 1); y <= int(cy + radius + 1); ++y)
        for (int x = int(cx - radius - 1); x <= int(cx + radius + 1); ++x)
            blend(x, y, color, radius + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
}

void Canvas::ring(double cx, double cy, double radius, Rgb color, double width) {
    for (int y = int(cy - radius - width - 1); y <= int(cy + radius + width + 1); ++y)
        for (int x = int(cx - radius - width - 1); x <= int(cx + radius + width + 1); ++x)
            blend(x, y, color, width / 2 + 0.5 - std::abs(std::hypot(x + 0.5 - cx, y + 0.5 - cy) - radius));
}

void Canvas::fillRect(double x0, double y0, double x1, double y1, Rgb color) {
    if (x1 < x0) std::swap(x0, x1);
    if (y1 < y0) std::swap(y0, y1);
    for (int y = int(std::floor(y0)); y < int(std::ceil(y1)); ++y) {
        const double cy = std::min(y1, y + 1.0) - std::max(y0, double(y));
        for (int x = int(std::floor(x0)); x < int(std::ceil(x1)); ++x) {
            const double cx = std::min(x1, x + 1.0) - std::max(x0, double(x));
            blend(x, y, color, cx * cy);
        }
    }
}

void Canvas::text(double x, double y, const std::string& s, Rgb color, double scale) {
    // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z, colour).
    static thread_local std::vector<char> buffer(1 << 16);
    std::string copy = s;
    const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(), int(buffer.size()));
    for (int q = 0; q < quads; ++q) {
        const float* v = reinterpret_cast<const float*>(buffer.data() + q * 64);
        const double qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];  // vertices 0 and 2 are opposite corners
        fillRect(x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, color);
    }
}

double Canvas::textWidth(const std::string& s, double scale) {
    std::string copy = s;
    return stb_easy_font_width(copy.data()) * scale;
}

double Canvas::textHeight(double scale) { return 7 * scale; }

void Canvas::savePng(const std::string& path) const { writePng(path, width_, height_, rgba_); }

}  // namespace lightlab::bench
