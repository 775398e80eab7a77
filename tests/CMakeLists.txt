include(GoogleTest)

# Tests mirror the source tree: tests/<module>/[<component>/]<name>_test.cpp tests the code in
# <module>/[<component>/]. Each file is one executable, so that a failing build of one module's
# tests never hides another's, and links the library of the code it tests (plus what it names).

# Test support: scratch folders, the bevsim binary's path, and the synthetic scenes.
add_library(bevsim_test_support INTERFACE)
target_compile_definitions(bevsim_test_support INTERFACE
  BEVSIM_BINARY="$<TARGET_FILE:bevsim>"
  BEVSIM_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
target_link_libraries(bevsim_test_support INTERFACE bevsim_options)

add_library(bevsim_test_scenes STATIC support/demo_intersection.cpp)
target_link_libraries(bevsim_test_scenes PUBLIC bevsim_sim_world PRIVATE bevsim_options)

# bevsim_test(<dir>/<name> LIBS <libraries>): tests/<dir>/<name>.cpp as test_<dir>_<name>.
function(bevsim_test path)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  string(REPLACE "/" "_" target "test_${path}")
  get_filename_component(dir ${path} DIRECTORY)
  string(REPLACE "/" "." prefix "${dir}")
  add_executable(${target} ${path}.cpp)
  target_link_libraries(${target} PRIVATE ${arg_LIBS} bevsim_test_support
                        GTest::gtest GTest::gmock GTest::gtest_main)
  if(path MATCHES "^tools/")
    add_dependencies(${target} bevsim)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 TEST_PREFIX "${prefix}."
                       PROPERTIES TIMEOUT 600)
endfunction()

bevsim_test(planner/banded_test LIBS bevsim_planner)
bevsim_test(planner/min_jerk_test LIBS bevsim_planner)
bevsim_test(planner/planner_test LIBS bevsim_planner)
bevsim_test(planner/trajectory_test LIBS bevsim_planner)

bevsim_test(sim/world/world_test LIBS bevsim_sim_world)
bevsim_test(sim/world/events_test LIBS bevsim_sim_world)
bevsim_test(sim/world/scenario_test LIBS bevsim_sim_world)
bevsim_test(sim/sumo/conventions_test LIBS bevsim_sim_sumo)
bevsim_test(sim/sumo/sumo_world_test LIBS bevsim_sim_sumo)
bevsim_test(sim/bev/rasterizer_test LIBS bevsim_sim_bev bevsim_test_scenes)
bevsim_test(sim/bev/rasterizer_scenario_test LIBS bevsim_sim_bev bevsim_sim_sumo)
bevsim_test(sim/score/scorer_test LIBS bevsim_sim_score)
bevsim_test(sim/score/metrics_test LIBS bevsim_sim_score)
bevsim_test(sim/log/log_test LIBS bevsim_sim_log SQLite::SQLite3)
bevsim_test(sim/log/summary_test LIBS bevsim_sim_log)

bevsim_test(agent/dataset_test LIBS bevsim_agent_plain)
bevsim_test(agent/gpt_config_test LIBS bevsim_agent_plain)
if(TARGET bevsim_agent_gpt)
  bevsim_test(agent/gpt_test LIBS bevsim_agent_gpt)
  bevsim_test(agent/gpt_paper_test LIBS bevsim_agent_gpt)
endif()

foreach(name cli_run_test cli_tools_test closed_loop_cli_test mpi_cli_test regress_test
             report_browser_test report_cli_test report_test)
  bevsim_test(tools/${name} LIBS bevsim_tools)
endforeach()

# The component rules of docs/DESIGN.md: the tree passes them, and a planted violation fails.
add_test(NAME layout.component_rules
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-components.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layout.component_rules_catch_a_violation
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/layout/planted_violation_test.sh
                 ${PROJECT_SOURCE_DIR})

# Benchmarks: tests/bench/<name>_bench.cpp, one executable each (run by hand, never timed in
# tests).
foreach(name bev_bench dataset_bench log_bench loop_bench planner_bench score_bench gpt_bench)
  if(name STREQUAL "gpt_bench" AND NOT TARGET bevsim_agent_gpt)
    continue()
  endif()
  add_executable(${name} bench/${name}.cpp)
  target_link_libraries(${name} PRIVATE bevsim_agent bevsim_sim bevsim_test_support
                        bevsim_test_scenes benchmark::benchmark_main)
endforeach()
