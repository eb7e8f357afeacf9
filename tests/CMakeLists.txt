# Unit tests mirror the sources; CLI tests run the real executable through CTest.
include(GoogleTest)

add_executable(odesim_tests
  scenes/cannon_test.cpp
)
target_link_libraries(odesim_tests PRIVATE odesim_core odesim_warnings GTest::gtest_main)
gtest_discover_tests(odesim_tests DISCOVERY_TIMEOUT 60)
