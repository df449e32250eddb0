# Runs `pum run FILE --out OUT` and requires exit code 2, a message on stderr and no output.
# Called by CTest: cmake -DPUM=... -DFILE=... -DOUT=... -P expect_input_error.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PUM} run ${FILE} --out ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2 for ${FILE}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "^pum: error: [^\n]+")
  message(FATAL_ERROR "expected 'pum: error: <path>: <message>' on stderr, got: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "bad input must write nothing, but ${OUT} exists")
endif()
message(STATUS "${err}")
