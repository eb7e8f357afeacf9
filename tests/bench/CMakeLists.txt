# The benchmark program (scripts/bench): odesim's loop against Boost.Odeint and a hand-written RK4, the
# trajectory CSV against bare fmt, then the ratio table. Built by the default build; not a CTest test.
find_package(benchmark CONFIG REQUIRED)

add_executable(odesim_bench
  odesim_bench.cpp
  ratio_table.cpp
)
target_link_libraries(odesim_bench PRIVATE odesim_core odesim_warnings benchmark::benchmark)
