#pragma once
// The benchmark's pictures: error against time (log-log) with the Pareto front, and how the cost
// grows with the number of lights and the resolution.
#include <string>
#include <utility>
#include <vector>

namespace lightlab::bench {

struct ParetoPoint {
    std::string label;  ///< "fast exact", "naive", ...
    std::string path;   ///< naive | explained | fast (chooses the colour)
    double nsPerPixelLight = 0;
    double error = 0;  ///< max abs error against the double reference (0 for the reference itself)
};

/// What the error-against-time picture says about its axes, its colours and its data.
struct ParetoLabels {
    std::string xAxis = "time: nanoseconds per pixel-light (wall clock, all threads)";
    std::string yAxis = "error: largest difference of a linear colour value from the double reference (log)";
    std::string footnote = "Errors over covered pixels away from spot cone edges (bench/README.md). Log-log.";
    std::vector<std::pair<std::string, std::string>> legend = {
        {"naive", "naive"}, {"explained", "explained"}, {"fast", "fast"}};  ///< path (colour), its name
};

/// Log-log scatter of error against time; the points no other point beats in both are the Pareto
/// front, drawn filled and joined by a staircase. A zero error sits on the bottom edge, labelled.
void writeParetoPlot(const std::string& file, const std::string& title, const std::vector<ParetoPoint>& points,
                     const ParetoLabels& labels = {});

struct GrowthSeries {
    std::string label;
    std::string path;                ///< colour as above
    std::vector<double> x, seconds;  ///< number of lights or pixels; seconds per frame
};

/// Two log-log panels: seconds per frame against the number of lights, and against pixels.
void writeGrowthPlot(const std::string& file, const std::string& title, const std::vector<GrowthSeries>& byLights,
                     const std::vector<GrowthSeries>& byPixels);

}  // namespace lightlab::bench
