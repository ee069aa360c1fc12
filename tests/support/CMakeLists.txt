# main() for MPI GoogleTest binaries, and small helpers shared by tests.
add_library(fsi_gtest_mpi_main STATIC gtest_mpi_main.cpp)
target_link_libraries(fsi_gtest_mpi_main PUBLIC GTest::gtest MPI::MPI_CXX)
target_include_directories(fsi_gtest_mpi_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The guard of fsi_fail_if_no_gtest_ran (cmake/FsiTesting.cmake) must turn a filter that matches
# no test into a failure: this registration runs a real test binary with such a filter and is
# expected to fail (WILL_FAIL). Without the guard GoogleTest exits 0 and this test fails.
add_test(NAME testing.filter_matching_nothing_fails COMMAND config_rules --gtest_filter=NoSuchSuite.*)
fsi_fail_if_no_gtest_ran(testing.filter_matching_nothing_fails)
set_tests_properties(testing.filter_matching_nothing_fails PROPERTIES WILL_FAIL TRUE LABELS unit)
