# Generate the config reference (docs/config.md) from the programs' --print-config-reference.
#
#   cmake -DPROGRAMS_FILE=<file: one executable per line> -DOUTPUT=<file>
#         [-DCOMPARE_WITH=<docs/config.md> -DREGENERATE=<command shown on mismatch>]
#         -P generate_config_reference.cmake
#
# With COMPARE_WITH, fails when the generated text differs from it, printing a diff and the
# command that regenerates it.
foreach(var PROGRAMS_FILE OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "generate_config_reference.cmake: -D${var}=... is required")
  endif()
endforeach()

file(STRINGS "${PROGRAMS_FILE}" programs)
set(text "<!-- Generated from the config readers by the build target update_config_reference; do not edit. -->\n")
string(APPEND text "# Configuration reference\n\n")
string(APPEND text "Every key each program reads from its YAML config, produced by running the program's "
                   "reader in document mode (`PROGRAM --print-config-reference`). Keys are dotted "
                   "paths; `list[]` stands for every item of a list. A key marked *when* exists only "
                   "when the selector named there has that value. Any key can be overridden on the "
                   "command line with `--set path=value` (list items by index: `list.0.key=value`).\n\n")
foreach(program IN LISTS programs)
  execute_process(COMMAND "${program}" --print-config-reference
                  OUTPUT_VARIABLE section ERROR_VARIABLE errors RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${program} --print-config-reference failed (${status}):\n${errors}")
  endif()
  string(APPEND text "${section}")
endforeach()
string(REGEX REPLACE "\n+$" "\n" text "${text}")
file(WRITE "${OUTPUT}" "${text}")

if(DEFINED COMPARE_WITH)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}" "${COMPARE_WITH}"
                  RESULT_VARIABLE different)
  if(different)
    find_program(DIFF diff)
    if(DIFF)
      execute_process(COMMAND ${DIFF} -u "${COMPARE_WITH}" "${OUTPUT}")
    endif()
    message(FATAL_ERROR "${COMPARE_WITH} is out of date with the config readers.\n"
                        "Regenerate it with:\n  ${REGENERATE}\n")
  endif()
endif()
