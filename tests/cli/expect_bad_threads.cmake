# Runs `pum run FILE --out OUT ARGS...` (with the environment ENV, "NAME=VALUE", if given) and
# requires exit code 2, a message naming NAMED (--threads or PUM_THREADS) and no output.
# Called by CTest: cmake -DPUM=... -DFILE=... -DOUT=... -DARGS=... -DENV=... -DNAMED=... -P expect_bad_threads.cmake
file(REMOVE_RECURSE ${OUT})
set(command ${PUM} run ${FILE} --out ${OUT} ${ARGS})
if(ENV)
  set(command ${CMAKE_COMMAND} -E env ${ENV} ${command})
endif()
execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2 for ${ARGS} ${ENV}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "^pum: error: ${NAMED}: expected an integer >= 1")
  message(FATAL_ERROR "expected 'pum: error: ${NAMED}: expected an integer >= 1 ...' on stderr, got: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "bad input must write nothing, but ${OUT} exists")
endif()
message(STATUS "${err}")
