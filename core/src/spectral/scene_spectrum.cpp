// The CIE tables shared by every scene with spectra (scene_spectrum.hpp).
#include "lightlab/spectral/scene_spectrum.hpp"

#include <mutex>

namespace lightlab {

const ColordData& sharedColordData() {
    // Read on first use and kept: every spectral scene and frame needs the colour-matching functions.
    // A failed read is not kept, so that a later call reports the problem again.
    static std::mutex mutex;
    static std::unique_ptr<ColordData> data;
    std::lock_guard lock(mutex);
    if (!data) data = std::make_unique<ColordData>(ColordData::open());
    return *data;
}

}  // namespace lightlab
