#pragma once
/// \file ies_file.hpp
/// IES LM-63 photometric data files ("IES files"), the tables lighting manufacturers publish for the
/// goniometric light source (E8). Every edition in use is read: 1986 (no version line), 1991
/// (`IESNA91`), 1995 (`IESNA:LM-63-1995`), 2002 (`IESNA:LM-63-2002`) and 2019 (`IES:LM-63-2019`).
/// The reader is tolerant where real files are (commas, spaces or line breaks between numbers, CRLF or
/// LF, Latin-1 bytes, a trailing `END` or Ctrl-Z, no final newline, unknown keywords) and strict about
/// the numbers: a missing, malformed or out-of-range value is an InputError naming the file, the line
/// and what was expected. docs/photometry.md describes the format field by field.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

enum class IesEdition { LM63_1986, LM63_1991, LM63_1995, LM63_2002, LM63_2019 };
/// "LM-63-1986", ...
std::string_view toString(IesEdition);

/// One `[KEYWORD] value` line of the header; `[MORE]` lines are appended to the previous value.
struct IesKeyword {
    std::string key;    ///< without the brackets, as written (upper case by the standard)
    std::string value;  ///< UTF-8 (Latin-1 bytes converted)
    int line = 0;
};

/// The TILT block: how the lamp's output changes when the luminaire is tilted (metal-halide lamps).
struct IesTilt {
    enum class Kind { None, Include, File };
    Kind kind = Kind::None;
    std::string fileName;             ///< TILT=<file>: the file named (resolved next to the IES file)
    int lampToLuminaireGeometry = 0;  ///< 1 vertical base up/down, 2 horizontal along C0, 3 horizontal along C90
    std::vector<double> anglesDeg;    ///< ascending tilt angles
    std::vector<double> factors;      ///< multiplying factor at each tilt angle
    /// The factor at a tilt angle, linear between the given angles and constant beyond them; 1 without tilt data.
    double factorAt(double tiltDeg) const;
};

struct IesFile {
    std::string path;  ///< for messages
    IesEdition edition = IesEdition::LM63_1986;
    std::string versionLine;  ///< the first line as written ("" for 1986 files)
    std::vector<IesKeyword> keywords;
    std::vector<std::string> freeText;  ///< header lines without a keyword (the 1986 label lines)
    IesTilt tilt;

    int lampCount = 1;
    double lumensPerLamp = 0;  ///< −1: absolute photometry (the candela values are the luminaire's own)
    double candelaMultiplier = 1;
    int photometricType = 1;                   ///< 1 = type C, 2 = type B, 3 = type A
    int unitsType = 2;                         ///< 1 = feet, 2 = metres (of the luminous opening)
    double width = 0, length = 0, height = 0;  ///< luminous opening, in the file's units (signs encode shapes)
    double ballastFactor = 1;
    double thirdFactor =
        1;  ///< 1986–1995: ballast-lamp photometric factor; 2002: "future use"; 2019: file generation type
    double inputWatts = 0;

    std::vector<double> verticalDeg;    ///< as in the file
    std::vector<double> horizontalDeg;  ///< as in the file
    std::vector<double>
        candela;  ///< [iHorizontal * verticalDeg.size() + iVertical], as in the file (before multipliers)

    std::vector<std::string> warnings;  ///< deviations from the standard that were tolerated

    bool absolutePhotometry() const { return lumensPerLamp < 0; }
    /// Lamps × lumens per lamp; 0 for absolute photometry or when the file gives 0.
    double declaredLampLumens() const;
    /// The factor the file's candela values are multiplied by: candela multiplier × ballast factor
    /// (× the ballast-lamp photometric factor in editions before 2002, where it has that meaning).
    double candelaScale() const;
    /// The value of a keyword ("LUMINAIRE", "MANUFAC", ...), if present.
    std::optional<std::string> keyword(std::string_view key) const;
    /// The luminous opening in words, in metres ("point", "0.097 m circle", "1.24 m × 1.24 m rectangle").
    std::string luminousOpening() const;
    double metresPerUnit() const { return unitsType == 1 ? 0.3048 : 1.0; }
};

/// Parse the bytes of an IES file; `fileName` names it in messages and locates TILT=<file>.
/// Throws InputError(fileName, "line N", problem).
IesFile parseIes(std::string_view bytes, const std::string& fileName);
/// Read and parse a file; a missing or unreadable file is an InputError too.
IesFile loadIes(const std::string& path);

}  // namespace lightlab
