#pragma once
// A tiny rasteriser for the benchmark's plots: anti-aliased lines and disks, rectangles, and text
// from stb_easy_font (a public-domain vector font, Debian's libstb-dev), written with core's writePng.
#include <cstdint>
#include <string>
#include <vector>

namespace lightlab::bench {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
public:
    Canvas(int width, int height, Rgb background);
    int width() const { return width_; }
    int height() const { return height_; }

    /// A line of the given width (pixels), anti-aliased by its distance to each pixel centre.
    void line(double x0, double y0, double x1, double y1, Rgb color, double width = 1.5);
    /// A dashed line (dash and gap in pixels).
    void dashedLine(double x0, double y0, double x1, double y1, Rgb color, double width, double dash, double gap);
    void disk(double cx, double cy, double radius, Rgb color);
    void ring(double cx, double cy, double radius, Rgb color, double width = 1.5);
    void fillRect(double x0, double y0, double x1, double y1, Rgb color);
    /// Text with its top-left corner at (x, y); `scale` 2 gives ~14 px tall capitals.
    void text(double x, double y, const std::string& text, Rgb color, double scale = 2);
    /// The text's width and height in pixels at that scale.
    static double textWidth(const std::string& text, double scale = 2);
    static double textHeight(double scale = 2);

    void savePng(const std::string& path) const;

private:
    void blend(int x, int y, Rgb color, double coverage);
    int width_, height_;
    std::vector<std::uint8_t> rgba_;
};

}  // namespace lightlab::bench
