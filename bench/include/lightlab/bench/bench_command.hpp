#pragma once
/// \file bench_command.hpp
/// `lightlab bench [--quick] [--csv FILE] [--plot FILE.png] ...`: run time against error for every
/// path (naive, explained, fast) and every variant of the fast path, with a naive baseline measured
/// in the same run (bench/README.md; the CSV: docs/design.md#bench-csv).
#include <string>
#include <vector>

namespace lightlab::bench {

/// Runs the benchmark; returns the process exit code (0 done, 1 bad input, 2 wrong usage).
int benchCommand(const std::vector<std::string>& args);

}  // namespace lightlab::bench
