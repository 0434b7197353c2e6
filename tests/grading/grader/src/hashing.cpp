#include "lightlab_grading/hashing.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace lightlab::grading {

void ContentHash::add(std::string_view bytes) {
    for (unsigned char c : bytes) {
        a_ = (a_ ^ c) * 0x100000001b3ull;
        b_ = (b_ ^ c) * 0x100000001b3ull;
        b_ ^= b_ >> 29;
    }
    // A separator, so that add("ab") + add("c") differs from add("a") + add("bc").
    a_ = (a_ ^ 0xff) * 0x100000001b3ull;
    b_ = (b_ ^ bytes.size()) * 0x100000001b3ull;
}

void ContentHash::addFile(const std::string& path) {
    std::string contents;
    if (readWholeFile(path, contents))
        add(contents);
    else
        add("<unreadable:" + path + ">");
}

std::string ContentHash::hex() const {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%016llx%016llx", static_cast<unsigned long long>(a_),
                  static_cast<unsigned long long>(b_));
    return buffer;
}

bool readWholeFile(const std::string& path, std::string& contents) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    contents = s.str();
    return true;
}

}  // namespace lightlab::grading
