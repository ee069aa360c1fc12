# main() for MPI GoogleTest binaries, and small helpers shared by tests.
add_library(fsi_gtest_mpi_main STATIC gtest_mpi_main.cpp)
target_link_libraries(fsi_gtest_mpi_main PUBLIC GTest::gtest MPI::MPI_CXX)
target_include_directories(fsi_gtest_mpi_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
