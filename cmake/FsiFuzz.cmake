# libFuzzer targets (tests/fuzz), built only in a separate configure with FSI_FUZZ=ON and clang++:
#
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DFSI_FUZZ=ON \
#         -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
#
# (bench/fuzz/run does exactly this). The whole project is compiled with -fsanitize=fuzzer-no-link
# so that libFuzzer sees coverage inside the code under test, not only in the fuzz target; only the
# fuzz executables link libFuzzer's main (-fsanitize=fuzzer).
#
#   fsi_add_fuzzer(NAME fuzz_x SOURCES fuzz_x.cpp LIBS fsi_common_config)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FSI_FUZZ=ON needs clang++ (libFuzzer); this configure uses "
                      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Use bench/fuzz/run, or "
                      "-DCMAKE_CXX_COMPILER=clang++ in a fresh build directory.")
endif()

function(fsi_add_fuzzer)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${F_NAME} ${F_SOURCES})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS})
  target_compile_options(${F_NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${F_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()
