cmake_minimum_required(VERSION 3.25)
project(odesim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ODESIM_WERROR "Treat warnings as errors" OFF)
option(ODESIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ODESIM_FUZZ "Build the libFuzzer target tests/fuzz (clang only; implies ODESIM_SANITIZE)" OFF)
option(ODESIM_COVERAGE "Build with gcov instrumentation (scripts/coverage)" OFF)
if(ODESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ODESIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ODESIM_SANITIZE ON)
endif()
if(ODESIM_SANITIZE)
  # Any report is fatal: a test that triggers one fails.
  # Three of UndefinedBehaviorSanitizer's checks are off: with them, clang 14 stops inlining Eigen's
  # expression templates (every `a + h * b` on a 3-vector becomes a dozen calls) and the studies run
  # 5 to 8 times slower. object-size is subsumed by AddressSanitizer, which checks every access against
  # the real bounds of the heap, stack or global object; a null dereference still stops the test, as
  # AddressSanitizer's SEGV report; alignment is the one check lost (src/ casts no pointers).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=object-size,alignment,null
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # Eigen's own assertions (index and size checks) are off, as in Release: AddressSanitizer checks the
  # memory they guard, and without them the sanitized build compiles in two thirds of the time and its
  # tests run a quarter faster.
  add_compile_definitions(EIGEN_NO_DEBUG)
endif()
if(ODESIM_COVERAGE)
  add_compile_options(--coverage -O0)
  add_link_options(--coverage)
endif()

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(GTest REQUIRED CONFIG)
# Tableau files (src/io/tableau_file.cpp): TOML read by toml++, each coefficient's arithmetic evaluated by
# muParser. Debian ships both as shared libraries only, so odesim is linked dynamically (it was a static
# PIE before tableau files; see the README's Performance section).
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(muparser 2.3 REQUIRED CONFIG)

# Warnings for our own targets only.
add_library(odesim_warnings INTERFACE)
target_compile_options(odesim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       $<$<BOOL:${ODESIM_WERROR}>:-Werror>)

# Everything but main: scenes, methods, the loop, analysis, I/O and the subcommands.
add_library(odesim_core STATIC
  src/scenes/cannon.cpp
  src/scenes/spring.cpp
  src/analysis/convergence.cpp
  src/analysis/stability.cpp
  src/analysis/tableau.cpp
  src/analysis/timing.cpp
  src/io/output_file.cpp
  src/io/progress.cpp
  src/io/summary.cpp
  src/io/tableau_file.cpp
  src/cli/tableau_methods.cpp
  src/cli/validators.cpp
  src/cli/flags.cpp
  src/cli/scene_setup.cpp
  src/cli/cannon_setup.cpp
  src/cli/spring_setup.cpp
  src/cli/run_options.cpp
  src/cli/study.cpp
  src/cli/config_file.cpp
  src/cli/words.cpp
  src/cli/commands.cpp
  src/cli/sweep_command.cpp
  src/cli/order_command.cpp
  src/cli/timing_command.cpp
  src/cli/stability_command.cpp
  src/cli/aim_command.cpp
  src/cli/methods_command.cpp
  src/cli/version.cpp
  src/cli/app.cpp
)
target_include_directories(odesim_core PUBLIC src)
# Headers nearly every translation unit parses (fmt, Eigen, the standard library's), parsed once into a
# precompiled header. Not CLI11: its header defines objects that every includer must compile, so a
# translation unit that does not declare flags must not include it.
set(ODESIM_HEAVY_HEADERS <fmt/format.h> <Eigen/Core> <Eigen/LU> <functional> <optional> <string>
                         <variant> <vector>)
target_precompile_headers(odesim_core PRIVATE ${ODESIM_HEAVY_HEADERS})
# CLI11 2.1 is header-only and has no precompiled mode: every translation unit that calls it compiles the
# inline functions it calls. Its three includers are compiled as one (the others one by one).
set_target_properties(odesim_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(src/cli/app.cpp src/cli/flags.cpp src/cli/config_file.cpp src/cli/words.cpp
                            TARGET_DIRECTORY odesim_core PROPERTIES UNITY_GROUP cli11)
target_link_libraries(odesim_core PUBLIC Eigen3::Eigen CLI11::CLI11 fmt::fmt Boost::headers
                      PRIVATE muparser::muparser tomlplusplus::tomlplusplus odesim_warnings)

target_compile_definitions(odesim_core PRIVATE ODESIM_VERSION="${PROJECT_VERSION}")
if(ODESIM_FUZZ)
  # Coverage feedback for the fuzzer from the code it runs (the tests' own objects need none); the
  # fuzzer's main is linked only into odesim_fuzz.
  target_compile_options(odesim_core PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(odesim src/main.cpp)
target_link_libraries(odesim PRIVATE odesim_core odesim_warnings)

enable_testing()
add_subdirectory(tests)
