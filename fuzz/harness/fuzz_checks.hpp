#pragma once
// The properties the fuzzers check (docs/numerics.md, "Fuzzing"). One function per fuzz target; each
// takes the raw bytes of one input. A broken property throws Violation: the libFuzzer target turns it
// into a crash (and libFuzzer saves the input), the ctest replay (tests/stress/test_fuzz_replay.cpp)
// into a failed test. Every other outcome -- a result, or an InputError naming file, field and value --
// is what malformed input is allowed to produce.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace fuzzcheck {

/// A property the fuzzed code must keep was broken.
struct Violation : std::logic_error {
    using std::logic_error::logic_error;
};

/// Scene JSON: parseScene ends in a Scene or an InputError(file, field, ...); a Scene keeps the ranges
/// the reader promises, writes back and reads again, and shades to finite numbers.
void checkSceneText(const std::uint8_t* data, std::size_t size);

/// IES LM-63 text: parseIes ends in an IesFile or an InputError(file, "line N", ...); the table made from
/// it has ascending angles and finite values ≥ 0, samples to finite values ≥ 0 anywhere, finite flux
/// (bilinear).
void checkIesText(const std::uint8_t* data, std::size_t size);

/// CGATS spectral text (docs/spectral.md#data): parseCgats and spectraFromCgats end in spectra or an
/// InputError(file, "line N, FIELD", ...); an accepted spectrum covers 380-780 nm with finite, increasing
/// samples (values >= 0 unless it is a basis function), reads finite anywhere, and a light's XYZ, x, y
/// and sRGB are finite.
void checkSpectrumText(const std::uint8_t* data, std::size_t size);

/// Arbitrary floats as one surface point, one light, a material and a model: the explained path in
/// float and double gives finite numbers in range for every finite input (or std::invalid_argument for a
/// normal without direction).
void checkExplainedShading(const std::uint8_t* data, std::size_t size);

/// Arbitrary floats as a few pixels and lights: the fast path's image is finite, and where the inputs
/// stay within what scene files allow it matches the explained double path loosely. A no-op when the
/// fast path is not built (fastShadingAvailable() tells).
void checkFastShading(const std::uint8_t* data, std::size_t size);
bool fastShadingAvailable();

/// Shared by the checks: an InputError must name its file, and a field or a line unless the text is not
/// even JSON; anything else thrown is a Violation.
void requireClearInputError(const std::exception& e, const std::string& fileName);

}  // namespace fuzzcheck
