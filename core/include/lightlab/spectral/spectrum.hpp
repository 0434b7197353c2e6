#pragma once
/// \file spectrum.hpp
/// A spectrum: values at increasing wavelengths (any spacing), read between them by linear
/// interpolation (docs/spectral.md#spectrum). Outside its first and last wavelength a spectrum keeps
/// its end values (CIE 15's advice for missing data at the ends of a range); colorimetry never reads
/// there, because every spectrum it is given must cover 380-780 nm (spectral_table.hpp checks files,
/// coversVisibleRange() anything else).
#include <cstddef>
#include <string>
#include <vector>

namespace lightlab {

/// The range LightLab integrates over and every spectrum must cover (docs/spectral.md#range).
inline constexpr double kVisibleFirstNm = 380.0;
inline constexpr double kVisibleLastNm = 780.0;

class Spectrum {
public:
    Spectrum() = default;
    /// At least two samples, finite strictly increasing wavelengths (nm) and finite values; otherwise
    /// std::invalid_argument (readers check their input first and name the file and line).
    Spectrum(std::vector<double> wavelengthsNm, std::vector<double> values);

    /// The value at `nm`: linear between the two neighbouring samples, the end value outside.
    double at(double nm) const;

    const std::vector<double>& wavelengthsNm() const { return nm_; }
    const std::vector<double>& values() const { return values_; }
    std::size_t size() const { return nm_.size(); }
    bool empty() const { return nm_.empty(); }
    double firstNm() const { return nm_.front(); }
    double lastNm() const { return nm_.back(); }
    bool coversVisibleRange() const { return !empty() && firstNm() <= kVisibleFirstNm && lastNm() >= kVisibleLastNm; }

    /// Every value times k.
    Spectrum scaled(double k) const;

private:
    std::vector<double> nm_, values_;
};

/// The product of two spectra sampled at `stepNm` from 380 to 780 nm (the reflected light r(λ) S(λ)).
Spectrum product(const Spectrum& a, const Spectrum& b, double stepNm = 1.0);

}  // namespace lightlab
