# One Catch2 main, compiled once; one test program per lib/ module (tests/<module>/*.cpp).
# Each program is registered twice with CTest: its quick cases (label "quick") and the cases
# tagged [slow] (label "slow"). The sanitizer build runs the quick label only.
find_package(Catch2 2.13 REQUIRED)
add_library(pum_catch_main OBJECT catch_main.cpp)
target_link_libraries(pum_catch_main PUBLIC Catch2::Catch2)

function(pum_test module)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources} $<TARGET_OBJECTS:pum_catch_main>)
  target_link_libraries(test_${module} PRIVATE ${ARG_LIBS} Catch2::Catch2)
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${module} PRIVATE PUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${module}.quick COMMAND test_${module} "~[slow]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${module}.quick PROPERTIES LABELS quick)
  add_test(NAME ${module}.slow COMMAND test_${module} "[slow]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${module}.slow PROPERTIES LABELS slow)
endfunction()

pum_test(core LIBS pum_core)
pum_test(geometry LIBS pum_geometry)
pum_test(pu LIBS pum_pu)
pum_test(quadrature LIBS pum_quadrature)
pum_test(enrichment LIBS pum_enrichment pum_space)
pum_test(space LIBS pum_space)
pum_test(solvers LIBS pum_solvers)
pum_test(post LIBS pum_post)
pum_test(assembly LIBS pum_assembly)
pum_test(physics LIBS pum_physics)
pum_test(problem LIBS pum_problem)
pum_test(fracture LIBS pum_fracture)
pum_test(io LIBS pum_io)
# End-to-end Galerkin checks (patch tests, fitted convergence rates) through the io layer.
pum_test(convergence LIBS pum_io)

# Driver tests. Every problems/*.json runs as a smoke test (label "smoke"; studies, recognised
# by their "series"/"refine" keys, run with `pum study` and are labelled "slow" too) that is also
# its regression test (issue 9): tests/regression.py runs it and compares its DOFs and errors with
# tests/data/regression.json (recorded before the pipeline was made generic) to 1e-10 relative.
# Every malformed problem file must give exit code 2, a message and no output (label "quick").
if(TARGET pum)
  file(GLOB problem_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/*.json)
  foreach(f ${problem_files})
    get_filename_component(name ${f} NAME_WE)
    file(READ ${f} content)
    add_test(NAME smoke.${name}
             COMMAND ${PUM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/regression.py check $<TARGET_FILE:pum>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/regression.json ${f})
    if(content MATCHES "\"series\"|\"refine\"")
      # COST: studies are the longest tests (up to ~90 s); CTest starts the costliest first, so
      # they overlap the quick ones instead of running alone at the end of a clean run.
      set_tests_properties(smoke.${name} PROPERTIES LABELS "smoke;slow" COST 60)
    else()
      set_tests_properties(smoke.${name} PROPERTIES LABELS "smoke;quick")
    endif()
  endforeach()
  # malformed/: rejected by the parser (tests/io/test_problem_parser.cpp lists each one's path);
  # invalid_data/: valid files whose data fail where they are used (an expression that is not
  # finite in the domain): exit 2 all the same.
  file(GLOB malformed_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/malformed/*.json
       ${CMAKE_CURRENT_SOURCE_DIR}/io/invalid_data/*.json)
  foreach(f ${malformed_files})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME cli.malformed.${name}
             COMMAND ${CMAKE_COMMAND} -DPUM=$<TARGET_FILE:pum> -DFILE=${f}
                     -DOUT=${CMAKE_BINARY_DIR}/cli/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_input_error.cmake)
    set_tests_properties(cli.malformed.${name} PROPERTIES LABELS quick)
  endforeach()
  # Command-line misuse (issue 15): refused before any work, nothing left behind.
  foreach(case out_is_file out_unwritable input_is_directory result_is_directory study_out_is_file)
    add_test(NAME cli.${case}
             COMMAND ${CMAKE_COMMAND} -DPUM=$<TARGET_FILE:pum> -DSOURCE=${PROJECT_SOURCE_DIR}
                     -DWORK=${CMAKE_BINARY_DIR}/cli/${case} -DCASE=${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_cli_error.cmake)
    set_tests_properties(cli.${case} PROPERTIES LABELS quick)
  endforeach()
  # `pum grow` (issue 14): run, restart, and the restart of another problem (exit 2).
  add_test(NAME cli.grow
           COMMAND ${CMAKE_COMMAND} -DPUM=$<TARGET_FILE:pum> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/cli/grow -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_grow.cmake)
  set_tests_properties(cli.grow PROPERTIES LABELS "smoke;quick")
  # The seeded fuzzer (tests/fuzz.py, docs/reliability.md): PUM_FUZZ_CASES mutated problem files
  # under the exit-code contract, 2 at a time, 20 s and 4 GB each. The long run: -DPUM_FUZZ_CASES=5000.
  set(PUM_FUZZ_CASES 200 CACHE STRING "cases of the fuzz.quick test (tests/fuzz.py)")
  add_test(NAME fuzz.quick
           COMMAND ${PUM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.py $<TARGET_FILE:pum> --cases ${PUM_FUZZ_CASES}
                   --seed 1 --jobs 2 --timeout 20)
  set_tests_properties(fuzz.quick PROPERTIES LABELS quick TIMEOUT 600 COST 30)
  # The extremes matrix (tests/extremes.py, docs/extremes.md): every cell a correct result or a
  # typed error. About a minute on two cores, so in the Release run only.
  add_test(NAME extremes.matrix COMMAND ${PUM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/extremes.py $<TARGET_FILE:pum>)
  set_tests_properties(extremes.matrix PROPERTIES LABELS slow TIMEOUT 900 COST 40)
  # Thread counts: --threads and PUM_THREADS must be integers >= 1 (exit 2, nothing written).
  foreach(case "zero;--threads;0;" "negative;--threads;-1;" "text;--threads;x;" "env_zero;PUM_THREADS;;PUM_THREADS=0"
               "env_text;PUM_THREADS;;PUM_THREADS=two")
    list(GET case 0 name)
    list(GET case 1 named)
    list(GET case 2 value)
    list(GET case 3 env)
    set(args "")
    if(NOT "${value}" STREQUAL "")  # (if(value) is false for "0")
      set(args "--threads;${value}")
    endif()
    add_test(NAME cli.threads.${name}
             COMMAND ${CMAKE_COMMAND} -DPUM=$<TARGET_FILE:pum> -DFILE=${PROJECT_SOURCE_DIR}/tests/io/valid/base_problem.json
                     "-DARGS=${args}" -DENV=${env} -DNAMED=${named} -DOUT=${CMAKE_BINARY_DIR}/cli/threads_${name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_bad_threads.cmake)
    set_tests_properties(cli.threads.${name} PROPERTIES LABELS quick)
  endforeach()
endif()
