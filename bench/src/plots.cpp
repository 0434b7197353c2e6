// The benchmark's pictures (plots.hpp).
#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "canvas.hpp"

namespace lightlab::bench {

namespace {

const Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kMinorGrid{242, 242, 242}, kPaper{255, 255, 255};

Rgb colorFor(const std::string& path) {
    if (path == "naive") return {200, 60, 50};
    if (path == "explained") return {50, 90, 190};
    return {30, 140, 80};
}

std::string decadeLabel(int exponent) {
    if (exponent >= 0 && exponent <= 3) return std::to_string(int(std::lround(std::pow(10.0, exponent))));
    return "1e" + std::to_string(exponent);
}

/// A log-log panel in a rectangle of the canvas.
struct LogPanel {
    double left, top, right, bottom;
    int xLo, xHi, yLo, yHi;  // decades shown

    double px(double v) const { return left + (std::log10(v) - xLo) / (xHi - xLo) * (right - left); }
    double py(double v) const { return bottom - (std::log10(v) - yLo) / (yHi - yLo) * (bottom - top); }

    static void range(const std::vector<double>& values, int& lo, int& hi) {
        double mn = std::numeric_limits<double>::infinity(), mx = 0;
        for (double v : values)
            if (v > 0) mn = std::min(mn, v), mx = std::max(mx, v);
        if (!(mx > 0)) mn = 1, mx = 10;
        lo = int(std::floor(std::log10(mn) - 0.05));
        hi = int(std::ceil(std::log10(mx) + 0.05));
        if (hi <= lo) hi = lo + 1;
    }

    void draw(Canvas& c, const std::string& xLabel, const std::string& yLabel) const {
        for (int e = xLo; e < xHi; ++e)
            for (int m = 2; m <= 9; ++m) {
                const double x = px(m * std::pow(10.0, e));
                c.line(x, top, x, bottom, kMinorGrid, 1);
            }
        for (int e = yLo; e < yHi; ++e)
            for (int m = 2; m <= 9; ++m) {
                const double y = py(m * std::pow(10.0, e));
                c.line(left, y, right, y, kMinorGrid, 1);
            }
        for (int e = xLo; e <= xHi; ++e) {
            const double x = px(std::pow(10.0, e));
            c.line(x, top, x, bottom, kGrid, 1);
            const std::string s = decadeLabel(e);
            c.text(x - Canvas::textWidth(s) / 2, bottom + 10, s, kInk);
        }
        for (int e = yLo; e <= yHi; ++e) {
            const double y = py(std::pow(10.0, e));
            c.line(left, y, right, y, kGrid, 1);
            const std::string s = decadeLabel(e);
            c.text(left - 12 - Canvas::textWidth(s), y - Canvas::textHeight() / 2 - (e == yLo ? 8 : 0), s, kInk);
        }
        c.line(left, top, left, bottom, kInk, 1.5);
        c.line(left, bottom, right, bottom, kInk, 1.5);
        c.line(right, top, right, bottom, kInk, 1);
        c.line(left, top, right, top, kInk, 1);
        c.text((left + right) / 2 - Canvas::textWidth(xLabel) / 2, bottom + 32, xLabel, kInk);
        c.text(left, top - 24, yLabel, kInk);
    }
};

struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// Puts a label beside a point where it overlaps no earlier label (right, left, above, below).
void placeLabel(Canvas& c, std::vector<Box>& placed, double x, double y, const std::string& s, Rgb color) {
    const double w = Canvas::textWidth(s), h = Canvas::textHeight();
    const Box candidates[] = {{x + 9, y - h / 2, x + 9 + w, y + h / 2},   {x - 9 - w, y - h / 2, x - 9, y + h / 2},
                              {x - w / 2, y - 10 - h, x + w / 2, y - 10}, {x - w / 2, y + 10, x + w / 2, y + 10 + h},
                              {x + 9, y - 12 - h, x + 9 + w, y - 12},     {x + 9, y + 12, x + 9 + w, y + 12 + h}};
    for (const Box& b : candidates) {
        bool free = b.x0 >= 0 && b.x1 <= c.width();
        for (const Box& p : placed) free = free && !b.overlaps(p);
        if (free) {
            c.text(b.x0, b.y0, s, color);
            placed.push_back(b);
            return;
        }
    }
    c.text(candidates[0].x0, candidates[0].y0, s, color);  // crowded: accept an overlap
    placed.push_back(candidates[0]);
}

}  // namespace

void writeParetoPlot(const std::string& file, const std::string& title, const std::vector<ParetoPoint>& points,
                     const ParetoLabels& labels) {
    Canvas c(1500, 820, kPaper);
    std::vector<double> xs, ys;
    for (const auto& p : points) {
        xs.push_back(p.nsPerPixelLight);
        if (p.error > 0) ys.push_back(p.error);
    }
    LogPanel panel{130, 110, 950, 700, 0, 1, 0, 1};
    LogPanel::range(xs, panel.xLo, panel.xHi);
    LogPanel::range(ys, panel.yLo, panel.yHi);
    panel.yLo -= 1;  // room for the reference's zero on the bottom edge
    c.text(130, 16, title, kInk, 2.5);
    panel.draw(c, labels.xAxis, labels.yAxis);
    const double floorError = std::pow(10.0, panel.yLo);
    auto yOf = [&](double e) { return e > 0 ? std::max(e, floorError) : floorError; };

    // The Pareto front: sorted by time, a point is on it when it is more accurate than every faster one.
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return points[a].nsPerPixelLight < points[b].nsPerPixelLight ||
               (points[a].nsPerPixelLight == points[b].nsPerPixelLight && points[a].error < points[b].error);
    });
    std::vector<bool> front(points.size(), false);
    double best = std::numeric_limits<double>::infinity();
    std::vector<std::size_t> frontOrder;
    for (std::size_t i : order)
        if (points[i].error < best) {
            best = points[i].error;
            front[i] = true;
            frontOrder.push_back(i);
        }
    const Rgb frontColor{235, 150, 40};
    for (std::size_t k = 0; k + 1 < frontOrder.size(); ++k) {
        const auto& a = points[frontOrder[k]];
        const auto& b = points[frontOrder[k + 1]];
        const double ax = panel.px(a.nsPerPixelLight), ay = panel.py(yOf(a.error));
        const double bx = panel.px(b.nsPerPixelLight), by = panel.py(yOf(b.error));
        c.line(ax, ay, bx, ay, frontColor, 3);
        c.line(bx, ay, bx, by, frontColor, 3);
    }
    // Points carry numbers; the key on the right names them (labels beside crowded points would overlap).
    std::vector<Box> placed;
    const double keyX = 980;
    double keyY = 150;
    const double scale = 1.7;
    auto right = [&](double xRight, double y, const std::string& t, Rgb color) {
        c.text(xRight - Canvas::textWidth(t, scale), y, t, color, scale);
    };
    c.text(keyX, 110, "#", kInk, scale);
    c.text(keyX + 34, 110, "path, variant", kInk, scale);
    right(keyX + 395, 110, "ns/pl", kInk);
    right(keyX + 490, 110, "error", kInk);
    int number = 1;
    for (std::size_t i : order) {
        const auto& p = points[i];
        const double x = panel.px(p.nsPerPixelLight), y = panel.py(yOf(p.error));
        const Rgb color = colorFor(p.path);
        if (front[i])
            c.disk(x, y, 6, color);
        else
            c.ring(x, y, 5.5, color, 2);
        const std::string id = std::to_string(number);
        placeLabel(c, placed, x, y, id, color);
        char ns[32], err[32];
        std::snprintf(ns, sizeof ns, "%.2f", p.nsPerPixelLight);
        std::snprintf(err, sizeof err, "%.1e", p.error);
        right(keyX + 22, keyY, id, color);
        c.text(keyX + 34, keyY, p.label + (front[i] ? " *" : ""), color, scale);
        right(keyX + 395, keyY, ns, color);
        right(keyX + 490, keyY, p.error > 0 ? err : "0 (ref.)", color);
        keyY += 20;
        ++number;
    }
    keyY += 12;
    for (const auto& [path, name] : labels.legend) {
        c.disk(keyX + 6, keyY + 6, 6, colorFor(path));
        c.text(keyX + 18, keyY, name, kInk);
        keyY += 22;
    }
    c.line(keyX, keyY + 6, keyX + 30, keyY + 6, frontColor, 3);
    c.text(keyX + 38, keyY, "Pareto front (filled, *): nothing", kInk, scale);
    c.text(keyX + 38, keyY + 18, "else is both faster and more accurate", kInk, scale);
    c.text(130, 780, labels.footnote, kInk);
    c.savePng(file);
}

void writeGrowthPlot(const std::string& file, const std::string& title, const std::vector<GrowthSeries>& byLights,
                     const std::vector<GrowthSeries>& byPixels) {
    Canvas c(1400, 700, kPaper);
    c.text(110, 20, title, kInk, 2.5);
    auto panelFor = [&](double left, double right, const std::vector<GrowthSeries>& series, const std::string& xLabel) {
        std::vector<double> xs, ys;
        for (const auto& s : series) {
            xs.insert(xs.end(), s.x.begin(), s.x.end());
            for (double t : s.seconds) ys.push_back(t * 1e3);
        }
        LogPanel panel{left, 100, right, 580, 0, 1, 0, 1};
        LogPanel::range(xs, panel.xLo, panel.xHi);
        LogPanel::range(ys, panel.yLo, panel.yHi);
        panel.draw(c, xLabel, "milliseconds per frame (log)");
        std::vector<Box> placed;
        int row = 0;
        for (const auto& s : series) {
            Rgb color = colorFor(s.path);
            // The fast path's 1-thread series in a lighter green; the naive loop (also 1 thread) keeps its red.
            if (s.path == "fast" && s.label.find("1 thread") != std::string::npos) color = {120, 180, 140};
            for (std::size_t k = 0; k < s.x.size(); ++k) {
                const double x = panel.px(s.x[k]), y = panel.py(s.seconds[k] * 1e3);
                c.disk(x, y, 4.5, color);
                if (k + 1 < s.x.size()) c.line(x, y, panel.px(s.x[k + 1]), panel.py(s.seconds[k + 1] * 1e3), color, 2);
            }
            c.disk(left + 20, 120 + row * 22 + 6, 5, color);
            c.text(left + 32, 120 + row * 22, s.label, kInk);
            ++row;
        }
    };
    panelFor(110, 650, byLights, "number of lights (S1 geometry, 512 x 512)");
    panelFor(820, 1360, byPixels, "pixels (S1 at 256^2 ... 2048^2)");
    c.text(110, 660, "A cost proportional to the work is a line of slope 1.", kInk);
    c.savePng(file);
}

}  // namespace lightlab::bench
