#pragma once
/// \file cgats_file.hpp
/// CGATS.17 text files (the "IT8" format of ArgyllCMS and colord), as the Debian package colord-data
/// ships the CIE tables in them (docs/spectral.md#data). The file is: an identifier line (`SPECT`,
/// `CMF`, ...), keyword lines `KEYWORD value`, a field list between BEGIN_DATA_FORMAT and
/// END_DATA_FORMAT, and the values between BEGIN_DATA and END_DATA, one set (row) after another.
/// Values are separated by spaces or tabs; a value in double quotes may hold spaces; `#` starts a
/// comment. The reader is strict: a missing part, a count that does not match what the keywords say, a
/// set with too few values, or text after END_DATA is an InputError naming the file, the line and what
/// was expected. What the values mean is not its business (spectral_table.hpp reads spectra from it).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

struct CgatsKeyword {
    std::string name;   ///< as written (CGATS keywords are upper case)
    std::string value;  ///< without the quotes of a quoted string
    int line = 0;
};

/// One value of the data block, with the line it stands on (for messages).
struct CgatsCell {
    std::string text;
    int line = 0;
};

struct CgatsFile {
    std::string path;        ///< the name used in messages
    std::string identifier;  ///< the first line's word: SPECT, CMF, CTI1, ...
    std::vector<CgatsKeyword> keywords;
    std::vector<std::string> fields;           ///< the names between BEGIN_DATA_FORMAT and END_DATA_FORMAT
    int formatLine = 0;                        ///< the line of BEGIN_DATA_FORMAT
    int dataLine = 0;                          ///< the line of BEGIN_DATA
    std::vector<std::vector<CgatsCell>> sets;  ///< each has fields.size() cells

    const CgatsKeyword* keyword(std::string_view name) const;
};

/// Parses CGATS text; `fileName` names the file in messages. Throws InputError.
CgatsFile parseCgats(std::string_view bytes, const std::string& fileName);
/// Reads and parses a file; a missing file or a folder is an InputError naming it.
CgatsFile loadCgats(const std::string& path);

}  // namespace lightlab
