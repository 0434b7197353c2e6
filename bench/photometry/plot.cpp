#include "plot.hpp"
#include "studies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include "lightlab/image_io.hpp"

namespace lightlab::report {

namespace {

/// An RGB canvas with anti-aliased drawing by coverage.
class Canvas {
public:
    Canvas(int w, int h) : w_(w), h_(h), rgb_(std::size_t(w) * std::size_t(h) * 3, 255) {}
    int width() const { return w_; }
    int height() const { return h_; }

    void blend(int x, int y, Rgb c, double alpha) {
        if (x < 0 || y < 0 || x >= w_ || y >= h_ || alpha <= 0) return;
        alpha = std::min(alpha, 1.0);
        unsigned char* p = &rgb_[(std::size_t(y) * std::size_t(w_) + std::size_t(x)) * 3];
        p[0] = (unsigned char)std::lround(p[0] * (1 - alpha) + c.r * alpha);
        p[1] = (unsigned char)std::lround(p[1] * (1 - alpha) + c.g * alpha);
        p[2] = (unsigned char)std::lround(p[2] * (1 - alpha) + c.b * alpha);
    }
    void fillRect(double x0, double y0, double x1, double y1, Rgb c) {
        for (int y = int(std::floor(y0)); y < int(std::ceil(y1)); ++y)
            for (int x = int(std::floor(x0)); x < int(std::ceil(x1)); ++x) {
                const double cover = std::max(0.0, std::min(x + 1.0, x1) - std::max(double(x), x0)) *
                                     std::max(0.0, std::min(y + 1.0, y1) - std::max(double(y), y0));
                blend(x, y, c, cover);
            }
    }
    /// A segment of the given width; coverage from the distance to the segment.
    void line(double ax, double ay, double bx, double by, double width, Rgb c) {
        const double r = width / 2;
        const int x0 = int(std::floor(std::min(ax, bx) - r - 1)), x1 = int(std::ceil(std::max(ax, bx) + r + 1));
        const int y0 = int(std::floor(std::min(ay, by) - r - 1)), y1 = int(std::ceil(std::max(ay, by) + r + 1));
        const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                const double t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
                const double d = std::hypot(px - (ax + t * dx), py - (ay + t * dy));
                blend(x, y, c, r + 0.5 - d);
            }
    }
    void disc(double cx, double cy, double radius, Rgb c) {
        for (int y = int(cy - radius - 1); y <= int(cy + radius + 1); ++y)
            for (int x = int(cx - radius - 1); x <= int(cx + radius + 1); ++x)
                blend(x, y, c, radius + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
    }
    /// Text at (x, y) (top-left), stb_easy_font's 1-pixel quads scaled by `scale`; vertical turns it
    /// 90° counter-clockwise (for the y axis label), (x, y) then being its bottom-left.
    void text(double x, double y, const std::string& s, double scale, Rgb c, bool vertical = false) {
        static char buffer[200000];
        const int quads = stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof buffer);
        const float* v = reinterpret_cast<const float*>(buffer);
        for (int q = 0; q < quads; ++q) {
            const float* quad = v + q * 16;  // four vertices of (x, y, z, colour) = 4 floats each
            const double qx0 = quad[0], qy0 = quad[1], qx1 = quad[8], qy1 = quad[9];
            if (!vertical)
                fillRect(x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, c);
            else
                fillRect(x + qy0 * scale, y - qx1 * scale, x + qy1 * scale, y - qx0 * scale, c);
        }
    }
    static double textWidth(const std::string& s, double scale) {
        return stb_easy_font_width(const_cast<char*>(s.c_str())) * scale;
    }
    std::vector<std::uint8_t> rgba() const {
        std::vector<std::uint8_t> out(std::size_t(w_) * std::size_t(h_) * 4);
        for (std::size_t i = 0; i < std::size_t(w_) * std::size_t(h_); ++i) {
            out[4 * i] = rgb_[3 * i];
            out[4 * i + 1] = rgb_[3 * i + 1];
            out[4 * i + 2] = rgb_[3 * i + 2];
            out[4 * i + 3] = 255;
        }
        return out;
    }

private:
    int w_, h_;
    std::vector<unsigned char> rgb_;
};

std::string decadeLabel(int e) {
    if (e >= 0 && e <= 4) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
        return buf;
    }
    return "1e" + std::to_string(e);
}

void drawChart(Canvas& canvas, const Chart& chart, int ox, int oy, int w, int h) {
    const Rgb ink{40, 40, 40}, grid{225, 225, 225}, minorGrid{242, 242, 242};
    const double scale = 2.0;
    const double left = ox + 86, right = ox + w - 20, top = oy + 50, bottom = oy + h - 62;
    // Data range over every series (positive values only: log axes).
    double xmin = std::numeric_limits<double>::infinity(), xmax = 0, ymin = xmin, ymax = 0;
    for (const Series& s : chart.series)
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!(s.x[i] > 0) || !(s.y[i] > 0)) continue;
            xmin = std::min(xmin, s.x[i]);
            xmax = std::max(xmax, s.x[i]);
            ymin = std::min(ymin, s.y[i]);
            ymax = std::max(ymax, s.y[i]);
        }
    if (!(xmax > 0)) return;
    const int ex0 = int(std::floor(std::log10(xmin))), ex1 = int(std::ceil(std::log10(xmax) - 1e-9));
    const int ey0 = int(std::floor(std::log10(ymin))), ey1 = int(std::ceil(std::log10(ymax) - 1e-9));
    const double lx0 = ex0, lx1 = std::max(ex1, ex0 + 1), ly0 = ey0, ly1 = std::max(ey1, ey0 + 1);
    auto X = [&](double x) { return left + (std::log10(x) - lx0) / (lx1 - lx0) * (right - left); };
    auto Y = [&](double y) { return bottom - (std::log10(y) - ly0) / (ly1 - ly0) * (bottom - top); };

    // Grid: decades with labels, minor lines at 2…9.
    for (int e = int(lx0); e <= int(lx1); ++e) {
        for (int m = 2; m <= 9 && e < int(lx1); ++m)
            canvas.line(X(m * std::pow(10.0, e)), top, X(m * std::pow(10.0, e)), bottom, 1, minorGrid);
        canvas.line(X(std::pow(10.0, e)), top, X(std::pow(10.0, e)), bottom, 1, grid);
        const std::string label = decadeLabel(e);
        canvas.text(X(std::pow(10.0, e)) - Canvas::textWidth(label, scale) / 2, bottom + 8, label, scale, ink);
    }
    for (int e = int(ly0); e <= int(ly1); ++e) {
        for (int m = 2; m <= 9 && e < int(ly1); ++m)
            canvas.line(left, Y(m * std::pow(10.0, e)), right, Y(m * std::pow(10.0, e)), 1, minorGrid);
        canvas.line(left, Y(std::pow(10.0, e)), right, Y(std::pow(10.0, e)), 1, grid);
        const std::string label = decadeLabel(e);
        canvas.text(left - 8 - Canvas::textWidth(label, scale), Y(std::pow(10.0, e)) - 7, label, scale, ink);
    }
    canvas.line(left, bottom, right, bottom, 1.5, ink);
    canvas.line(left, top, left, bottom, 1.5, ink);
    canvas.text(left, oy + 14, chart.title, scale, ink);
    canvas.text((left + right) / 2 - Canvas::textWidth(chart.xLabel, scale) / 2, bottom + 32, chart.xLabel, scale, ink);
    canvas.text(ox + 10, (top + bottom) / 2 + Canvas::textWidth(chart.yLabel, scale) / 2, chart.yLabel, scale, ink,
                true);

    // Series: reference lines first (behind), then data.
    for (int pass = 0; pass < 2; ++pass)
        for (const Series& s : chart.series) {
            if ((pass == 0) != s.dashed) continue;
            for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
                if (!(s.x[i] > 0 && s.y[i] > 0 && s.x[i + 1] > 0 && s.y[i + 1] > 0)) continue;
                const double ax = X(s.x[i]), ay = Y(s.y[i]), bx = X(s.x[i + 1]), by = Y(s.y[i + 1]);
                if (!s.dashed) {
                    canvas.line(ax, ay, bx, by, 2.5, s.color);
                    continue;
                }
                const double len = std::hypot(bx - ax, by - ay);
                for (double t = 0; t < len; t += 14)
                    canvas.line(ax + (bx - ax) * t / len, ay + (by - ay) * t / len,
                                ax + (bx - ax) * std::min(len, t + 8) / len,
                                ay + (by - ay) * std::min(len, t + 8) / len, 1.8, s.color);
            }
            if (s.markers && !s.dashed)
                for (std::size_t i = 0; i < s.x.size(); ++i)
                    if (s.x[i] > 0 && s.y[i] > 0) canvas.disc(X(s.x[i]), Y(s.y[i]), 4, s.color);
        }

    // Legend in the top-right corner of the plot area.
    double widest = 0;
    for (const Series& s : chart.series) widest = std::max(widest, Canvas::textWidth(s.label, scale));
    for (const auto& n : chart.notes) widest = std::max(widest, Canvas::textWidth(n, scale) - 34);
    const double rows = double(chart.series.size() + chart.notes.size());
    const double lx = right - widest - 52, ly = chart.legendAtBottom ? bottom - rows * 20 - 10 : top + 8;
    canvas.fillRect(lx - 8, ly - 6, right - 4, ly + rows * 20 + 2, Rgb{255, 255, 255});
    double row = ly;
    for (const Series& s : chart.series) {
        if (s.dashed) {
            canvas.line(lx, row + 7, lx + 10, row + 7, 1.8, s.color);
            canvas.line(lx + 16, row + 7, lx + 26, row + 7, 1.8, s.color);
        } else {
            canvas.line(lx, row + 7, lx + 26, row + 7, 2.5, s.color);
            if (s.markers) canvas.disc(lx + 13, row + 7, 4, s.color);
        }
        canvas.text(lx + 34, row, s.label, scale, ink);
        row += 20;
    }
    for (const auto& n : chart.notes) {
        canvas.text(lx, row, n, scale, ink);
        row += 20;
    }
}

}  // namespace

void writePolarPng(const std::vector<PolarChart>& charts, int columns, const std::string& path, int size) {
    const int rows = (int(charts.size()) + columns - 1) / columns;
    Canvas canvas(size * std::min(columns, int(charts.size())), (size + 60) * rows);
    const Rgb ink{40, 40, 40}, grid{215, 215, 215};
    const double scale = 2.0, pi = 3.14159265358979323846;
    for (std::size_t k = 0; k < charts.size(); ++k) {
        const PolarChart& chart = charts[k];
        const double ox = double(k % std::size_t(columns)) * size, oy = double(k / std::size_t(columns)) * (size + 60);
        const double cx = ox + size / 2.0, cy = oy + 70 + size / 2.0, radius = size / 2.0 - 40;
        double peak = 0;
        for (const auto& c : chart.curves)
            for (double v : c.value) peak = std::max(peak, v);
        // A round scale: the peak up to 1, 2 or 5 × 10^k, rings at quarters.
        const double decade = std::pow(10.0, std::floor(std::log10(std::max(peak, 1e-300))));
        double top = decade;
        for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
            if (m * decade >= peak) {
                top = m * decade;
                break;
            }
        for (int ring = 1; ring <= 4; ++ring) {
            const double r = radius * ring / 4;
            for (int i = 0; i < 180; ++i) {
                const double a0 = 2 * pi * i / 180, a1 = 2 * pi * (i + 1) / 180;
                canvas.line(cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1),
                            1, grid);
            }
            char label[48];
            std::snprintf(label, sizeof label, "%g %s", top * ring / 4, chart.unit.c_str());
            canvas.text(cx + 0.71 * r + 4, cy - 0.71 * r - 12, label, 1.5,
                        Rgb{120, 120, 120});  // beside the 135° spoke
        }
        for (int a = 0; a < 360; a += 30) {  // spokes every 30° from the axis (down)
            const double t = a * pi / 180;
            canvas.line(cx, cy, cx + radius * std::sin(t), cy + radius * std::cos(t), 1, grid);
        }
        canvas.text(cx - 6, cy + radius + 6, "0", 1.5, Rgb{120, 120, 120});
        canvas.text(cx + radius + 4, cy - 6, "90", 1.5, Rgb{120, 120, 120});
        canvas.text(cx - 10, cy - radius - 16, "180", 1.5, Rgb{120, 120, 120});
        for (const auto& c : chart.curves)
            for (std::size_t i = 0; i + 1 < c.angleDeg.size(); ++i) {
                auto at = [&](std::size_t j, double& x, double& y) {
                    const double t = c.angleDeg[j] * pi / 180, r = radius * c.value[j] / top;
                    x = cx + r * std::sin(t);
                    y = cy + r * std::cos(t);  // the axis points down the page
                };
                double ax, ay, bx, by;
                at(i, ax, ay);
                at(i + 1, bx, by);
                canvas.line(ax, ay, bx, by, 2.5, c.color);
            }
        canvas.text(ox + 12, oy + 10, chart.title, scale, ink);
        double row = oy + 36;
        for (const auto& c : chart.curves) {
            canvas.line(ox + 12, row + 7, ox + 36, row + 7, 2.5, c.color);
            canvas.text(ox + 42, row, c.label, scale, ink);
            row += 20;
        }
    }
    writePng(path, canvas.width(), canvas.height(), canvas.rgba());
}

Series slopeLine(const std::string& label, double slope, double x0, double y0, double xMin, double xMax, Rgb color) {
    Series s;
    s.label = label;
    s.color = color;
    s.dashed = true;
    s.markers = false;
    for (double x : {xMin, xMax}) {
        s.x.push_back(x);
        s.y.push_back(y0 * std::pow(x / x0, slope));
    }
    return s;
}

void writeChartsPng(const std::vector<Chart>& charts, int columns, const std::string& path, int width, int height) {
    const int rows = (int(charts.size()) + columns - 1) / columns;
    Canvas canvas(width * std::min(columns, int(charts.size())), height * rows);
    for (std::size_t i = 0; i < charts.size(); ++i)
        drawChart(canvas, charts[i], int(i % std::size_t(columns)) * width, int(i / std::size_t(columns)) * height,
                  width, height);
    writePng(path, canvas.width(), canvas.height(), canvas.rgba());
}

double logLogSlope(const std::vector<double>& x, const std::vector<double>& y, double xMin, double xMax) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!(x[i] >= xMin && x[i] <= xMax && x[i] > 0 && y[i] > 0)) continue;
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        n += 1;
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double d = n * sxx - sx * sx;
    return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : 0.0;
}

}  // namespace lightlab::report
