// lightlab_error_table: the error measurement of docs/numerics.md ("Measured error").
//   lightlab_error_table [--samples N] [--seed S] [--threads T] [--no-fast] [--markdown FILE]
// Prints the Markdown table (and writes it to FILE). Exit 1 when any result was NaN or Inf.
// The default of 10^7 samples takes a few minutes on 2 cores (Release).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "error_measurement.hpp"
#include "fast_path_hook.hpp"

int main(int argc, char** argv) {
    stress::MeasureConfig config;
    config.samples = 10'000'000;
    std::string markdownFile;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "error: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--samples")
            config.samples = std::stoull(value());
        else if (a == "--seed")
            config.seed = std::stoull(value());
        else if (a == "--threads")
            config.threads = unsigned(std::stoul(value()));
        else if (a == "--no-fast")
            config.fastPath = false;
        else if (a == "--markdown")
            markdownFile = value();
        else {
            std::cerr
                << "usage: lightlab_error_table [--samples N] [--seed S] [--threads T] [--no-fast] [--markdown FILE]\n";
            return 2;
        }
    }
    stress::enableFastPathIfBuilt();
    const stress::ErrorTable table = stress::measureErrors(config);
    const std::string markdown = stress::toMarkdown(table, config);
    std::cout << markdown;
    if (!markdownFile.empty()) std::ofstream(markdownFile) << markdown;
    // The worst inputs of each cell, for whoever wants to look at them.
    auto worst = [](const char* path, const stress::ErrorStats(&cells)[stress::kTerms][stress::kExponentRanges]) {
        for (int t = 0; t < stress::kTerms; ++t)
            for (int r = 0; r < stress::kExponentRanges; ++r) {
                const stress::ErrorStats& s = cells[t][r];
                if (s.values == 0) continue;
                std::cerr << path << " " << stress::termName(stress::Term(t)) << " ("
                          << stress::exponentRangeName(stress::ExponentRange(r)) << "):\n  worst ULP: " << s.worstUlp
                          << "\n  worst ULP of the scale: " << s.worstScale << "\n";
            }
    };
    worst("float", table.floatVsDouble);
    if (table.haveFast) worst("fast", table.fastVsDouble);
    worst("double", table.doubleVsLongDouble);
    return table.nonFiniteResults == 0 ? 0 : 1;
}
