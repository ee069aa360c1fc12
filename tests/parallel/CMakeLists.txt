# Partitioning, distributed mesh, halo exchange, reductions and block redistribution, on 1 to 4 ranks.
fsi_add_mpi_gtest(NAME parallel_test
                  SOURCES partition_test.cpp distributed_mesh_test.cpp halo_exchange_test.cpp
                          reductions_test.cpp block_redistribution_test.cpp
                  LIBS fsi_common_parallel
                  RANKS 1 2 3 4
                  LABELS mpi)
target_include_directories(parallel_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
