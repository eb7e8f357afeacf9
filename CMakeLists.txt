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
option(ODESIM_TSAN "Build everything with ThreadSanitizer (scripts/tsan; clang)" OFF)
# A static executable starts without the dynamic loader, which with five shared libraries to load and
# relocate was more than a third of a default run's time (start-up 4.1 ms against 2.4 static, /bin/true
# 1.5: tests/bench/startup.py), and holds fewer pages (the 10⁸-step run's peak RSS 5.6 MB against 3.5).
# Not a PIE: relocating itself cost the static PIE 0.15 ms more, a sixth of what odesim adds to starting a
# process. fmt is then compiled in (src/io/fmt_compiled.cpp: Debian ships no static libfmt), and the tableau
# reader, which links toml++ and the shared muParser, is a program of its own (odesim-tableau) that odesim
# runs. The sanitizers and coverage need dynamic linking.
if(ODESIM_SANITIZE OR ODESIM_FUZZ OR ODESIM_COVERAGE OR ODESIM_TSAN)
  set(odesim_static_default OFF)
else()
  set(odesim_static_default ON)
endif()
option(ODESIM_STATIC "Link the odesim executable statically (fmt compiled in)" ${odesim_static_default})
if(ODESIM_STATIC AND (ODESIM_SANITIZE OR ODESIM_FUZZ OR ODESIM_COVERAGE OR ODESIM_TSAN))
  message(FATAL_ERROR "ODESIM_STATIC cannot be combined with the sanitizers, the fuzzer or coverage")
endif()
if(ODESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ODESIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ODESIM_SANITIZE ON)
endif()
if(ODESIM_SANITIZE)
  # Any report is fatal: a test that triggers one fails.
  # Four of UndefinedBehaviorSanitizer's checks are off. With object-size, alignment and null, clang 14
  # stops inlining Eigen's expression templates (every `a + h * b` on a 3-vector becomes a dozen calls)
  # and the studies run 5 to 8 times slower; pointer-overflow checks every pointer addition (each Eigen
  # coefficient accessed) and was a quarter of this build's compile time (cannon_setup.cpp 12.0 s with
  # it, 9.2 s without; AddressSanitizer alone 8.6 s). object-size is subsumed by AddressSanitizer, which
  # checks every access against the real bounds of the heap, stack or global object; a null dereference
  # still stops the test, as AddressSanitizer's SEGV report; an overflowed pointer that is dereferenced
  # is out of bounds, which AddressSanitizer reports too. Lost: misaligned access (src/ casts no
  # pointers) and a pointer that overflows without being dereferenced.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=object-size,alignment,null,pointer-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # Eigen's own assertions (index and size checks) are off, as in Release: AddressSanitizer checks the
  # memory they guard, and without them the sanitized build compiles in two thirds of the time and its
  # tests run a quarter faster.
  add_compile_definitions(EIGEN_NO_DEBUG)
endif()
if(ODESIM_TSAN)
  # Any data race reported is fatal (TSAN_OPTIONS, scripts/tsan): a test that triggers one fails.
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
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
# Tableau files: TOML read by toml++, each coefficient's arithmetic evaluated by muParser, both in the
# reader program odesim-tableau (below).
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(muparser 2.3 REQUIRED CONFIG)

# Warnings for our own targets only.
add_library(odesim_warnings INTERFACE)
target_compile_options(odesim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       $<$<BOOL:${ODESIM_WERROR}>:-Werror>)

# Everything but main: scenes, methods, the loop, analysis, I/O and the subcommands.
add_library(odesim_core STATIC
  # the longest to compile first, so that the two cores finish together
  src/cli/scenes/cannon_setup.cpp
  src/analysis/stability.cpp
  src/cli/scenes/spring_setup.cpp
  $<$<BOOL:${ODESIM_STATIC}>:src/io/fmt_compiled.cpp>
  src/cli/commands/aim_command.cpp
  src/cli/commands/stability_command.cpp
  src/core/linear_algebra.cpp
  src/cli/commands/sweep_command.cpp
  src/cli/commands.cpp
  src/analysis/tableau.cpp
  src/analysis/prediction.cpp
  src/cli/commands/order_command.cpp
  src/cli/commands/timing_command.cpp
  src/io/summary.cpp
  src/cli/flags/validators.cpp
  src/analysis/drift.cpp
  src/cli/commands/study.cpp
  src/scenes/cannon.cpp
  src/scenes/spring.cpp
  src/methods/registry.cpp
  src/core/tableau.cpp
  src/analysis/convergence.cpp
  src/analysis/error_coefficient.cpp
  src/analysis/verdict.cpp
  src/analysis/timing.cpp
  src/io/output_file.cpp
  src/io/progress.cpp
  src/io/tableau_file.cpp
  src/cli/base/tableau_methods.cpp
  src/cli/flags/flags.cpp
  src/cli/scenes/scene_setup.cpp
  src/cli/scenes/run_options.cpp
  src/cli/scenes/scenes.cpp
  src/cli/config_file.cpp
  src/cli/flags/words.cpp
  src/cli/scenes/verdict_warning.cpp
  src/cli/commands/drift_command.cpp
  src/cli/commands/methods_command.cpp
  src/cli/version.cpp
  src/cli/app.cpp
)
target_include_directories(odesim_core PUBLIC src)
# The tableau library (src/methods/tableaus/*.toml) compiled in: each file's text in a generated source,
# rewritten when a file is added, removed or edited (a configure dependency).
file(GLOB odesim_tableau_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/methods/tableaus/*.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${odesim_tableau_files})
set(odesim_library_entries "")
foreach(odesim_tableau_file IN LISTS odesim_tableau_files)
  get_filename_component(odesim_tableau_name ${odesim_tableau_file} NAME_WLE)
  file(READ ${odesim_tableau_file} odesim_tableau_text)
  string(APPEND odesim_library_entries
         "    {\"${odesim_tableau_name}\", R\"odesim_toml(${odesim_tableau_text})odesim_toml\"},\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/tableau_library.cpp CONTENT
"// Generated by CMakeLists.txt from src/methods/tableaus/*.toml: do not edit.
#include \"methods/tableau_library.hpp\"

namespace odesim {
namespace {
constexpr LibraryTableau library[] = {
${odesim_library_entries}};
} // namespace

std::span<const LibraryTableau> tableau_library() {
    return library;
}

} // namespace odesim
" @ONLY)
target_sources(odesim_core PRIVATE ${CMAKE_BINARY_DIR}/generated/tableau_library.cpp)
# Headers nearly every translation unit parses, parsed once into a precompiled header: fmt, Eigen, the
# standard library's, and the project's headers that most files include (the registry with every method,
# the tableau and the loop; the scenes; the summary), whose Eigen types and standard templates are then
# instantiated once rather than in each includer (about 10 % of a clean build's compiler time: the README's
# section for contributors). The price: a change to one of those headers rebuilds every file of the target
# (about half included them before). Not CLI11: its header defines objects that every includer must
# compile, so a translation unit that does not declare flags must not include it.
set(ODESIM_HEAVY_HEADERS <fmt/format.h> <Eigen/Core> <Eigen/LU> <functional> <optional> <string>
                         <variant> <vector> ${PROJECT_SOURCE_DIR}/src/methods/registry.hpp
                         ${PROJECT_SOURCE_DIR}/src/scenes/cannon.hpp ${PROJECT_SOURCE_DIR}/src/scenes/spring.hpp
                         ${PROJECT_SOURCE_DIR}/src/io/summary.hpp)
target_precompile_headers(odesim_core PRIVATE ${ODESIM_HEAVY_HEADERS})
# CLI11 2.1 is header-only and has no precompiled mode: every translation unit that calls it compiles the
# inline functions it calls. Its four includers are compiled as one (the others one by one).
set_target_properties(odesim_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(src/cli/app.cpp src/cli/flags/flags.cpp src/cli/config_file.cpp src/cli/flags/words.cpp
                            TARGET_DIRECTORY odesim_core PROPERTIES UNITY_GROUP cli11)
# The small translation units are compiled in two groups as well: each alone spent most of its time
# loading the precompiled header and instantiating what the others instantiate again. Not the files that
# tests/odesim_tsan compiles again, instrumented (scene_setup.cpp, sweep_command.cpp, stability_command.cpp,
# summary.cpp): a group's object that the link pulls in for another file would define theirs twice.
set_source_files_properties(src/cli/scenes/scenes.cpp src/cli/scenes/run_options.cpp
                            src/cli/scenes/verdict_warning.cpp
                            src/cli/base/tableau_methods.cpp src/cli/version.cpp
                            src/cli/commands/methods_command.cpp src/cli/commands/drift_command.cpp
                            TARGET_DIRECTORY odesim_core PROPERTIES UNITY_GROUP small_cli)
set_source_files_properties(src/scenes/cannon.cpp src/scenes/spring.cpp src/methods/registry.cpp src/core/tableau.cpp
                            src/analysis/convergence.cpp src/analysis/error_coefficient.cpp
                            src/analysis/timing.cpp src/analysis/verdict.cpp src/io/progress.cpp
                            src/io/output_file.cpp src/io/tableau_file.cpp
                            TARGET_DIRECTORY odesim_core PROPERTIES UNITY_GROUP small_core)
# That unit, the largest, does without the precompiled header, so that it compiles while the header does
# (everything else waits for the header): 3 s more of its own CPU, 2 s less of the build's wall time (two
# clean builds each way, interleaved). The path is the name CMake gives the group's unit; were it to
# change, the unit would simply use the header again.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/odesim_core.dir/Unity/unity_cli11_cxx.cxx
                            TARGET_DIRECTORY odesim_core PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# It parses the command line, once a process, so it is compiled with less optimisation: -O1 (clang, 10.3
# s at -O3, 8.2 at -O1), and sanitized -O0 (CLI11's inline functions took 18 s of its -O2 compile).
if(ODESIM_SANITIZE)
  set(odesim_cli11_optimisation -O0)
else()
  set(odesim_cli11_optimisation -O1)
endif()
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/odesim_core.dir/Unity/unity_cli11_cxx.cxx
                            TARGET_DIRECTORY odesim_core PROPERTIES COMPILE_OPTIONS ${odesim_cli11_optimisation})
target_link_libraries(odesim_core PUBLIC Eigen3::Eigen CLI11::CLI11 Boost::headers PRIVATE odesim_warnings)
# A static odesim_core has fmt's headers (in the compiler's own search path) without its shared library: its
# compiled part is ours (src/io/fmt_compiled.cpp, in the list above).
if(NOT ODESIM_STATIC)
  target_link_libraries(odesim_core PUBLIC fmt::fmt)
endif()

include(GNUInstallDirs)
# The commit odesim is built from, for --version: regenerated at every build, rewritten only when it changes.
add_custom_target(odesim_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/build_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/src/cli/build_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_commit.cpp
  COMMENT "" VERBATIM)
target_sources(odesim_core PRIVATE ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
add_dependencies(odesim_core odesim_commit)
# --config NAME finds the installed scenarios from the binary's folder by this relative path (relocatable:
# any --prefix), or scenarios/ next to the binary in a build tree, where they are copied at configure time.
file(RELATIVE_PATH odesim_scenarios_from_bin /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${CMAKE_INSTALL_DATADIR}/odesim/scenarios)
file(RELATIVE_PATH odesim_reader_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/odesim)
target_compile_definitions(odesim_core PRIVATE ODESIM_VERSION="${PROJECT_VERSION}"
                           ODESIM_SCENARIOS_FROM_BIN="${odesim_scenarios_from_bin}"
                           ODESIM_READER_FROM_BIN="${odesim_reader_from_bin}"
                           ODESIM_BUILD_TREE="${CMAKE_BINARY_DIR}")
# odesim-tableau: the tableau file reader (toml++ and muParser, linked as the system's shared libraries), a
# program odesim_core runs (io/tableau_file.cpp, io/tableau_reader.h), written beside odesim in the build
# tree and installed in LIBDIR/odesim.
add_executable(odesim_tableau src/io/tableau_reader.cpp)
set_target_properties(odesim_tableau PROPERTIES OUTPUT_NAME odesim-tableau
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(odesim_tableau PRIVATE src)
target_link_libraries(odesim_tableau PRIVATE Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus
                      muparser::muparser odesim_warnings)
install(TARGETS odesim_tableau RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/odesim)
file(GLOB odesim_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
foreach(odesim_scenario IN LISTS odesim_scenarios)
  get_filename_component(odesim_scenario_file ${odesim_scenario} NAME)
  configure_file(${odesim_scenario} ${CMAKE_BINARY_DIR}/scenarios/${odesim_scenario_file} COPYONLY)
endforeach()
if(ODESIM_FUZZ)
  # Coverage feedback for the fuzzer from the code it runs (the tests' own objects need none); the
  # fuzzer's main is linked only into odesim_fuzz.
  target_compile_options(odesim_core PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(odesim src/main.cpp)
target_link_libraries(odesim PRIVATE odesim_core odesim_warnings)
if(ODESIM_STATIC)
  target_link_options(odesim PRIVATE -static)
endif()
# Every program linking odesim_core needs the reader at run time (the list below, after the tests). The
# dependency is theirs, not odesim_core's: on odesim_core, make built the reader first, alone, before any of
# odesim_core's files.

# The man page, from the --help of odesim and of every subcommand (help2man, through scripts/manpage):
# one source for the help and the page. Left out, with a warning, where help2man is missing.
find_program(ODESIM_HELP2MAN help2man)
if(ODESIM_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/odesim.1
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/manpage $<TARGET_FILE:odesim> ${CMAKE_BINARY_DIR}/odesim.1
    DEPENDS odesim ${PROJECT_SOURCE_DIR}/scripts/manpage ${PROJECT_SOURCE_DIR}/scripts/manpage.py
            ${PROJECT_SOURCE_DIR}/README.md VERBATIM)
  add_custom_target(odesim_man ALL DEPENDS ${CMAKE_BINARY_DIR}/odesim.1)
  install(FILES ${CMAKE_BINARY_DIR}/odesim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man page (scripts/setup.sh installs it)")
endif()

# cmake --install build --prefix PREFIX (after a build: neither it nor cpack builds anything first)
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
install(TARGETS odesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scripts/completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME odesim)
install(FILES ${odesim_scenarios} DESTINATION ${CMAKE_INSTALL_DATADIR}/odesim/scenarios)
file(GLOB odesim_plots CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plots/*.gp)
install(FILES ${odesim_plots} DESTINATION ${CMAKE_INSTALL_DATADIR}/odesim/plots)

# cpack -G DEB (in build/): odesim_VERSION_amd64.deb, installing under /usr. Its Depends are the shared
# libraries the binary links (dpkg-shlibdeps finds their packages); gnuplot and GNU parallel, which the
# plot scripts and scripts/sweep use, are suggested.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME odesim)
set(CPACK_PACKAGE_VENDOR odesim)
set(CPACK_PACKAGE_CONTACT "odesim developers <odesim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "fixed-step ODE integrators compared on a cannon and a spring")
set(CPACK_PACKAGE_DESCRIPTION "A command-line batch simulator of a 3D cannon and a 1D spring that compares
fixed-step ODE integrators (eight built in, Butcher tableau files for more) against the closed-form
solutions: trajectory CSV, error and cost summaries, convergence, stability and timing studies.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "gnuplot, parallel")
include(CPack)

enable_testing()
add_subdirectory(tests)
foreach(odesim_program IN ITEMS odesim odesim_tests odesim_tsan pendulum_cli odesim_bench odesim_fuzz)
  if(TARGET ${odesim_program})
    add_dependencies(${odesim_program} odesim_tableau)
  endif()
endforeach()
