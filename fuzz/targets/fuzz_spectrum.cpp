// libFuzzer target fuzz_spectrum: the property fuzzcheck::checkSpectrumText (fuzz/harness/fuzz_checks.hpp).
// Build and run: docs/numerics.md, "Fuzzing".
#include <cstdio>
#include <cstdlib>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    setenv("LIGHTLAB_THREADS", "1", 1);  // one input at a time: no thread pool per input
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
    try {
        fuzzcheck::checkSpectrumText(data, size);
    } catch (const fuzzcheck::Violation& v) {
        std::fprintf(stderr, "fuzz_spectrum: property violated: %s\n", v.what());
        std::abort();  // libFuzzer saves the input as crash-*
    }
    return 0;
}
