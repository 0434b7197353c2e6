#pragma once
// `lightlab check SPECTRUM` (docs/spectral.md#check), called from check_command.cpp.
#include <string>

namespace lightlab::cli {

/// A .sp file, a CIE illuminant's name (D65) or blackbody:T, and no file of that name exists.
bool isSpectrumArgument(const std::string& argument);
/// Prints x, y, CCT, Ra and R1-R14; exit code 0, or InputError for bad input.
int checkSpectrum(const std::string& argument);

}  // namespace lightlab::cli
