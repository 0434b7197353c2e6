#pragma once
// A small PNG line-chart writer for the photometry report (log-log convergence plots): axes with
// decade ticks, lines with markers, dashed reference slopes, a legend, text by stb_easy_font.
#include <string>
#include <vector>

namespace lightlab::report {

struct Rgb {
    unsigned char r = 0, g = 0, b = 0;
};

struct Series {
    std::string label;
    std::vector<double> x, y;
    Rgb color;
    bool dashed = false;  ///< reference lines (the expected slopes)
    bool markers = true;
};

struct Chart {
    std::string title, xLabel, yLabel;
    std::vector<Series> series;
    std::vector<std::string> notes;  ///< extra lines under the legend
    bool legendAtBottom = false;     ///< bottom-right instead of top-right (where the data leave room)
};

/// Charts side by side in a grid of `columns`, each `width` × `height` pixels, saved as PNG.
/// Both axes are logarithmic (every value must be > 0; others are skipped).
void writeChartsPng(const std::vector<Chart>& charts, int columns, const std::string& path, int width = 760,
                    int height = 560);

/// A polar diagram as on luminaire data sheets: the light's axis points down, angles from it.
struct PolarCurve {
    std::string label;
    std::vector<double> angleDeg, value;  ///< signed angle from the axis (right: +), value ≥ 0
    Rgb color;
};
struct PolarChart {
    std::string title, unit;  ///< unit for the ring labels ("cd")
    std::vector<PolarCurve> curves;
};
void writePolarPng(const std::vector<PolarChart>& charts, int columns, const std::string& path, int size = 560);

/// A reference line y = y0 · (x / x0)^slope over [xMin, xMax], for "N^-1/2" and the like.
Series slopeLine(const std::string& label, double slope, double x0, double y0, double xMin, double xMax, Rgb color);

}  // namespace lightlab::report
