#pragma once
// Run time against error of the spectral model's band widths and of the RGB model, on S1-spectral
// (docs/performance.md#spectral): the summary lines, the CSV and the picture.
#include <string>
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab::bench {

/// One way of shading S1-spectral, measured against the explained path per wavelength at 1 nm.
struct BandRow {
    std::string model;  ///< "spectral" or "rgb"
    int bandNm = 0;     ///< 1, 5, 10, 20; 0 for the RGB model
    int width = 0, height = 0;
    std::size_t coveredPixels = 0, lights = 0;
    double secondsPerFrame = 0;            ///< the explained path, the median of the samples
    double meanDeltaE = 0, maxDeltaE = 0;  ///< CIEDE2000 over the covered pixels, of the shown colours
    double nsPerPixelLight() const;
};

/// Shades `sceneFile` (a scene with spectra) by the explained path at 1, 5, 10 and 20 nm and in its
/// RGB model, at size × size, `samples` timed frames each (the median).
std::vector<BandRow> measureBandWidths(const std::string& sceneFile, int size, int samples);

/// The scene's RGB model: every light's colour the linear sRGB of its spectrum at the luminance of
/// its intensity, the ambient light likewise, every r_d and r_s that has a spectrum the linear sRGB
/// of that reflectance under D65 (sRGB's white, so a grey stays grey); colours without a spectrum as
/// they are. What an RGB renderer given the same lights and surfaces computes.
Scene rgbModelOf(const Scene& spectralScene);

/// One line per row for the terminal summary.
std::vector<std::string> bandWidthLines(const std::vector<BandRow>& rows);
void writeBandCsv(const std::string& file, const std::vector<BandRow>& rows);
/// Mean ΔE00 against time per pixel-light, log-log, drawn like the main error-against-time picture.
void writeBandPlot(const std::string& file, const std::string& title, const std::vector<BandRow>& rows);

}  // namespace lightlab::bench
