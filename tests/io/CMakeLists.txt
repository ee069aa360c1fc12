# XDMF/HDF5 series written collectively and read back serially; qoi.csv; summary.yaml.
# libxml2 (a test-only dependency) checks that the .xdmf is well-formed XML.
find_package(LibXml2 REQUIRED)
fsi_add_mpi_gtest(NAME io_test
                  SOURCES xdmf_writer_test.cpp xdmf_errors_test.cpp qoi_writer_test.cpp
                          summary_writer_test.cpp
                  LIBS fsi_common_io LibXml2::LibXml2 yaml-cpp
                  RANKS 1 2 3
                  LABELS mpi)
target_include_directories(io_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                           ${PROJECT_SOURCE_DIR}/tests/parallel)
