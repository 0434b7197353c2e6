# LightLab's libFuzzer targets (docs/numerics.md, "Fuzzing"). A project of its own, because libFuzzer
# needs clang while the main build uses GCC:
#
#   cmake -S fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz -j2
#   build-fuzz/fuzz_scene CORPUS_DIR ...        (tests/stages/fuzz.sh runs all of them briefly)
#
# Core (and the fast path, where it exists) is compiled again from ../core with coverage
# instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer. The property checks live in
# harness/ and are shared with the ctest replay of the corpora (tests/stress/test_fuzz_replay.cpp).
cmake_minimum_required(VERSION 3.25)
project(LightLabFuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzz targets need clang (libFuzzer): configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# -O1 -g with assertions on: the usual fuzzing build (fast to compile, asserts are checks too).
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g")
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g")
get_filename_component(LIGHTLAB_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# Everything is instrumented for coverage (fuzzer-no-link) and checked by ASan + UBSan; only the
# targets link libFuzzer's main.
add_compile_options(-Wall -Wextra -Wpedantic -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)
set(LIGHTLAB_SCENES_DIR ${LIGHTLAB_ROOT}/scenes)

# Highway compiles the fast path's kernel once per instruction set; instrumented, that one file takes
# longer than all the rest. Here: AVX2 and the portable EMU128 fallback only.
add_compile_definitions("HWY_DISABLED_TARGETS=(HWY_AVX3|HWY_AVX3_DL|HWY_SSE4|HWY_SSSE3)")

add_subdirectory(${LIGHTLAB_ROOT}/core ${PROJECT_BINARY_DIR}/core)

# The kernel keeps coverage instrumentation (the fuzzer still sees its branches) but not ASan/UBSan:
# with them clang needs a quarter of an hour for that file. Its memory safety is checked by the
# sanitizer stage (tests/stages/sanitize.sh) on the fast path's tests instead.
if(TARGET lightlab_fast)
  set_source_files_properties(${LIGHTLAB_ROOT}/core/src/fast/shade_kernel.cpp TARGET_DIRECTORY lightlab_fast
                              PROPERTIES COMPILE_OPTIONS "-fno-sanitize=address,undefined")
endif()

file(GLOB FUZZ_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(lightlab_fuzz_harness STATIC ${FUZZ_HARNESS_SOURCES})
target_include_directories(lightlab_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(lightlab_fuzz_harness PUBLIC lightlab::core)
if(TARGET lightlab_fast)
  target_link_libraries(lightlab_fuzz_harness PUBLIC lightlab_fast)  # brings LIGHTLAB_HAVE_FAST
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
foreach(target scene ies shading fast spectrum)
  add_executable(fuzz_${target} targets/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lightlab_fuzz_harness)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
