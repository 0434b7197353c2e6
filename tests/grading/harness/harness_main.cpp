// The exercise program's main loop (harness.hpp). Every write goes straight to the report file with
// write(2), one line per event, so a crash or an exit inside the student's code leaves a report
// that shows how far it got.
#include "harness.hpp"

#include <cxxabi.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>

#include "case_protocol.hpp"

namespace lightlab::grading::harness {

namespace {

namespace proto = lightlab::grading::protocol;

struct InputCase {
    long id = 0;
    std::vector<double> values;
};

struct Inputs {
    std::string exercise, nonce;
    std::vector<InputCase> cases;
};

bool readInputs(const char* path, Inputs& inputs, std::string& error) {
    std::ifstream file(path);
    if (!file) {
        error = std::string("cannot read ") + path;
        return false;
    }
    std::string line;
    std::size_t expected = 0;
    while (std::getline(file, line)) {
        const auto fields = proto::splitFields(line);
        if (fields.empty()) continue;
        if (fields[0] == proto::kInputsMagic) continue;
        if (fields[0] == "exercise" && fields.size() == 2)
            inputs.exercise = fields[1];
        else if (fields[0] == "nonce" && fields.size() == 2)
            inputs.nonce = fields[1];
        else if (fields[0] == "cases" && fields.size() == 2)
            expected = std::stoul(fields[1]);
        else if (fields[0] == "c" && fields.size() >= 3) {
            InputCase c;
            c.id = std::stol(fields[1]);
            const std::size_t count = std::stoul(fields[2]);
            if (fields.size() != 3 + count) {
                error = "malformed case line: " + line;
                return false;
            }
            c.values.resize(count);
            for (std::size_t i = 0; i < count; ++i) {
                if (!proto::parseNumber(fields[3 + i], c.values[i])) {
                    error = "malformed number in: " + line;
                    return false;
                }
            }
            inputs.cases.push_back(std::move(c));
        }
    }
    if (inputs.nonce.empty() || inputs.cases.size() != expected) {
        error = "incomplete inputs file";
        return false;
    }
    return true;
}

class ReportWriter {
public:
    explicit ReportWriter(int fd) : fd_(fd) {}
    bool line(const std::string& text) {
        std::string data = text + "\n";
        const char* p = data.data();
        std::size_t left = data.size();
        while (left > 0) {
            const ssize_t written = ::write(fd_, p, left);
            if (written <= 0) return false;
            p += written;
            left -= std::size_t(written);
        }
        return true;
    }

private:
    int fd_;
};

/// The words joined by single spaces (piece by piece: GCC 12 warns falsely, -Wrestrict, its bug
/// 105651, on chains like "o " + id + " " + ...).
std::string words(std::initializer_list<std::string_view> parts) {
    std::string line;
    for (std::string_view part : parts) {
        if (!line.empty()) line += ' ';
        line.append(part);
    }
    return line;
}

std::string demangledTypeName(const std::type_info& type) {
    int status = 0;
    std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
    return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

}  // namespace

double InputReader::next() {
    if (pos_ >= in_.size()) throw std::out_of_range("the grader's case has fewer numbers than this exercise reads");
    return in_[pos_++];
}

int runHarness(int argc, char** argv, const char* exerciseId, CaseFunction run) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s INPUTS REPORT (this program is run by tests/grade)\n", argv[0]);
        return 2;
    }
    const int fd = ::open(argv[2], O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        std::perror(argv[2]);
        return 2;
    }
    ReportWriter report(fd);
    report.line(words({proto::kReportMagic, std::to_string(proto::kVersion), exerciseId}));
    Inputs inputs;
    std::string error;
    if (!readInputs(argv[1], inputs, error)) {
        report.line(words({"error", proto::oneLine(error)}));
        return 2;
    }
    std::vector<double> out;
    for (const InputCase& c : inputs.cases) {
        const std::string id = std::to_string(c.id);
        report.line(words({"b", id}));
        out.clear();
        std::string result;
        try {
            run(c.values, out);
            result = words({"o", id, std::to_string(out.size())});
            for (double v : out) {
                result += ' ';
                result += proto::formatNumber(v, 9);
            }
        } catch (const exercise::NotImplemented& e) {
            result = words({"x", id, proto::kNotImplemented, proto::oneLine(e.what())});
        } catch (const std::exception& e) {
            std::string what = demangledTypeName(typeid(e));
            what += ": ";
            what += e.what();
            result = words({"x", id, proto::kException, proto::oneLine(what)});
        } catch (...) {
            result = words({"x", id, proto::kUnknownException, "an exception that is not a std::exception"});
        }
        if (!report.line(result)) return 3;
    }
    report.line(words({"end", inputs.nonce, std::to_string(inputs.cases.size())}));
    ::close(fd);
    std::fflush(nullptr);  // what the student printed reaches the grader, then stop right here
    std::_Exit(0);
}

}  // namespace lightlab::grading::harness
