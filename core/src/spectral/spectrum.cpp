// Spectrum: samples at increasing wavelengths, linear between them (docs/spectral.md#spectrum).
#include "lightlab/spectral/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lightlab {

Spectrum::Spectrum(std::vector<double> wavelengthsNm, std::vector<double> values)
    : nm_(std::move(wavelengthsNm)), values_(std::move(values)) {
    if (nm_.size() != values_.size()) throw std::invalid_argument("Spectrum: as many wavelengths as values expected");
    if (nm_.size() < 2) throw std::invalid_argument("Spectrum: at least two samples expected");
    for (std::size_t i = 0; i < nm_.size(); ++i) {
        if (!std::isfinite(nm_[i]) || !std::isfinite(values_[i]))
            throw std::invalid_argument("Spectrum: a sample is not finite");
        if (i > 0 && !(nm_[i] > nm_[i - 1])) throw std::invalid_argument("Spectrum: wavelengths must increase");
    }
}

double Spectrum::at(double nm) const {
    if (nm_.empty()) return 0.0;
    if (!(nm > nm_.front())) return values_.front();  // NaN reads as the first value, not NaN
    if (nm >= nm_.back()) return values_.back();
    const std::size_t hi = std::size_t(std::upper_bound(nm_.begin(), nm_.end(), nm) - nm_.begin());
    const std::size_t lo = hi - 1;
    const double t = (nm - nm_[lo]) / (nm_[hi] - nm_[lo]);
    return values_[lo] + t * (values_[hi] - values_[lo]);
}

Spectrum Spectrum::scaled(double k) const {
    Spectrum s = *this;
    for (double& v : s.values_) v *= k;
    return s;
}

Spectrum product(const Spectrum& a, const Spectrum& b, double stepNm) {
    std::vector<double> nm, v;
    const int n = int(std::lround((kVisibleLastNm - kVisibleFirstNm) / stepNm));
    for (int i = 0; i <= n; ++i) {
        const double l = kVisibleFirstNm + i * stepNm;
        nm.push_back(l);
        v.push_back(a.at(l) * b.at(l));
    }
    return Spectrum(std::move(nm), std::move(v));
}

}  // namespace lightlab
