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

# A write that fails (a file size limit) ends the job on every rank and in the partner, with the
# file and the OS error (output_fault.sh).
foreach(_case IN ITEMS xdmf qoi coupled)
  add_test(NAME output_fault.${_case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_fault.sh ${_case}
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  fsi_set_mpi_env(output_fault.${_case})
  set_tests_properties(output_fault.${_case} PROPERTIES LABELS "badinput" PROCESSORS 2
                       TIMEOUT 180)
endforeach()
