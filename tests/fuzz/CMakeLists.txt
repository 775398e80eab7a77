# libFuzzer targets (clang; BEVSIM_BUILD_FUZZ=ON, which the `asan` preset sets). The project's own
# code is built with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); the
# targets here link libFuzzer itself with -fsanitize=fuzzer.
#
#   fuzz_yaml        suite/scenario, tolerance and GPT-config YAML (sim/world/scenario.hpp, ...)
#   fuzz_results     results and baseline JSON (sim/world/results.hpp, tools/regress.hpp)
#   fuzz_plan        `bevsim plan` request JSON, through the real command (tools/cmd_plan.cpp)
#   fuzz_checkpoint  the GPT checkpoint container (agent/checkpoint.hpp)
#   fuzz_log         the SQLite driving-log reader (sim/log/log.hpp)
#
# Each has its seed corpus in tests/fuzz/<name>/corpus and, where it helps, a dictionary
# tests/fuzz/<name>.dict. ctest runs each for BEVSIM_FUZZ_SECONDS (label `fuzz`), corpus first: new
# inputs go to the build folder, crashes to <build>/tests/fuzz/<name>/crash-*. A long run by hand:
#   build/asan/tests/fuzz/fuzz_yaml -max_total_time=600 -dict=tests/fuzz/yaml.dict \
#       build/asan/tests/fuzz/yaml/corpus tests/fuzz/yaml/corpus
# The input of a finding that is not fixed yet goes to tests/fuzz/<name>/crashes/ (not run by
# ctest) and a fragment of its message to KNOWN below (tests/fuzz/fuzz_support.hpp:
# BEVSIM_FUZZ_ALLOW), so that CI stays green on what is already filed; once fixed, its input
# moves to corpus/ and its KNOWN entry goes, so that every CI run replays it.
set(BEVSIM_FUZZ_SECONDS 20 CACHE STRING "Seconds that ctest runs each fuzz target (label fuzz)")

function(bevsim_fuzz name)
  cmake_parse_arguments(arg "" "KNOWN" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp ${arg_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${arg_LIBS} bevsim_options)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work}/corpus)
  set(dict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -max_total_time=${BEVSIM_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${work}/ ${dict}
                   ${work}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/${name}/corpus)
  math(EXPR limit "${BEVSIM_FUZZ_SECONDS} * 3 + 60")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit}
                       ENVIRONMENT "BEVSIM_FUZZ_ALLOW=${arg_KNOWN}")
endfunction()

bevsim_fuzz(yaml LIBS bevsim_tools bevsim_agent_plain bevsim_sim_world)
bevsim_fuzz(results LIBS bevsim_tools bevsim_sim_world)
bevsim_fuzz(plan SOURCES plan_cli_main.cpp ${PROJECT_SOURCE_DIR}/tools/cmd_plan.cpp LIBS bevsim_tools yaml-cpp)
bevsim_fuzz(checkpoint LIBS bevsim_agent_plain)
bevsim_fuzz(log LIBS bevsim_sim_log)
