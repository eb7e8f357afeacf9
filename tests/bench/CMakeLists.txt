# The benchmark program (scripts/bench): odesim's loops as the CLI runs them against Boost.Odeint and a
# hand-written RK4 (built by clang here and by g++ in odeint_gxx), the trajectory CSV against bare fmt and
# csv_hand, then the ratio table. Not a CTest test, and not in the default build: scripts/bench builds
# the target odesim_bench.
find_package(benchmark CONFIG REQUIRED)

add_executable(odesim_bench
  odesim_bench.cpp
  ratio_table.cpp
)
target_link_libraries(odesim_bench PRIVATE odesim_core odesim_warnings benchmark::benchmark)
# The CLI's own ns_per_step is compared with the benchmark's figures: the program runs this executable.
target_compile_definitions(odesim_bench PRIVATE ODESIM_EXECUTABLE="$<TARGET_FILE:odesim>")
add_dependencies(odesim_bench odesim)
# The references compiled by g++ as well (odeint_gxx.cpp; odeint is much faster with it than with clang):
# odesim_bench runs that program and takes, per reference, the faster compiler's figure. (Boost's headers
# are in the compiler's default search path on Debian, where find_package found them.)
find_program(ODESIM_GXX NAMES g++ REQUIRED)
set(odeint_gxx ${CMAKE_CURRENT_BINARY_DIR}/odeint_gxx)
add_custom_command(OUTPUT ${odeint_gxx}
  COMMAND ${ODESIM_GXX} -std=c++20 -O3 -DNDEBUG -Wall -Wextra -I${PROJECT_SOURCE_DIR}/src
          "-isystem;$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem;>"
          ${CMAKE_CURRENT_SOURCE_DIR}/odeint_gxx.cpp -o ${odeint_gxx}
  DEPENDS odeint_gxx.cpp references.hpp ${PROJECT_SOURCE_DIR}/src/scenes/cannon.hpp
          ${PROJECT_SOURCE_DIR}/src/core/state.hpp
  COMMAND_EXPAND_LISTS
  COMMENT "Building the g++ references, odeint_gxx")
add_custom_target(odeint_gxx_build ALL DEPENDS ${odeint_gxx})
add_dependencies(odesim_bench odeint_gxx_build)
target_compile_definitions(odesim_bench PRIVATE ODEINT_GXX_EXECUTABLE="${odeint_gxx}")
# The hand-written program a trajectory run is measured against (a whole process each).
add_executable(csv_hand csv_hand.cpp)
target_link_libraries(csv_hand PRIVATE fmt::fmt odesim_warnings)
add_dependencies(odesim_bench csv_hand)
target_compile_definitions(odesim_bench PRIVATE CSV_HAND_EXECUTABLE="$<TARGET_FILE:csv_hand>")
