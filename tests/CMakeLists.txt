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

# bevsim_test(<dir>/<name> LIBS <libraries> [FIXTURE <ctest fixture>]): tests/<dir>/<name>.cpp
# as test_<dir>_<name>; with FIXTURE, its tests run after the fixture's setup test.
function(bevsim_test path)
  cmake_parse_arguments(arg "" "FIXTURE" "LIBS" ${ARGN})
  set(fixture)
  if(arg_FIXTURE)
    set(fixture FIXTURES_REQUIRED ${arg_FIXTURE})
  endif()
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
                       PROPERTIES TIMEOUT 600 ${fixture})
endfunction()

bevsim_test(planner/banded_test LIBS bevsim_planner)
bevsim_test(planner/min_jerk_test LIBS bevsim_planner)
bevsim_test(planner/planner_test LIBS bevsim_planner)
bevsim_test(planner/trajectory_test LIBS bevsim_planner)

bevsim_test(sim/world/world_test LIBS bevsim_sim_world)
bevsim_test(sim/world/events_test LIBS bevsim_sim_world)
bevsim_test(sim/world/scenario_test LIBS bevsim_sim_world)
bevsim_test(sim/world/route_test LIBS bevsim_sim_world)
bevsim_test(sim/sumo/conventions_test LIBS bevsim_sim_sumo)
bevsim_test(sim/sumo/sumo_world_test LIBS bevsim_sim_sumo)
bevsim_test(sim/bev/rasterizer_test LIBS bevsim_sim_bev bevsim_test_scenes)
# The rasterizer's kernels again with their AVX2 and scalar versions: the same golden bytes.
foreach(simd avx2 scalar)
  add_test(NAME sim.bev.rasterizer_test.${simd}
           COMMAND test_sim_bev_rasterizer_test --gtest_filter=-BevPicture.*)  # no scratch files
  set_tests_properties(sim.bev.rasterizer_test.${simd} PROPERTIES ENVIRONMENT BEVSIM_BEV_SIMD=${simd})
endforeach()
bevsim_test(sim/bev/rasterizer_scenario_test LIBS bevsim_sim_bev bevsim_sim_sumo)
bevsim_test(sim/score/scorer_test LIBS bevsim_sim_score)
bevsim_test(sim/score/metrics_test LIBS bevsim_sim_score)
bevsim_test(sim/score/behaviour_test LIBS bevsim_sim_score bevsim_test_scenes)
bevsim_test(sim/log/log_test LIBS bevsim_sim_log SQLite::SQLite3)
bevsim_test(sim/log/summary_test LIBS bevsim_sim_log)

bevsim_test(agent/dataset_test LIBS bevsim_agent_plain)
bevsim_test(agent/gpt_config_test LIBS bevsim_agent_plain)
bevsim_test(agent/idm_policy_test LIBS bevsim_agent_plain)
bevsim_test(agent/baselines_test LIBS bevsim_agent_plain)
bevsim_test(agent/prediction_test LIBS bevsim_agent_plain bevsim_test_scenes)
bevsim_test(agent/model_input_test LIBS bevsim_agent_plain)
if(TARGET bevsim_agent_gpt)
  bevsim_test(agent/gpt_test LIBS bevsim_agent_gpt)
  bevsim_test(agent/gpt_paper_test LIBS bevsim_agent_gpt)
  bevsim_test(agent/gpt_policy_test LIBS bevsim_agent_gpt bevsim_test_scenes)
endif()

foreach(name cli_run_test cli_tools_test closed_loop_cli_test faults_test mpi_cli_test paper4_cli_test regress_test
             report_browser_test report_cli_test report_test)
  bevsim_test(tools/${name} LIBS bevsim_tools)
endforeach()
bevsim_test(tools/bad_input_test LIBS bevsim_sim_log SQLite::SQLite3)
# Every policy on real OpenStreetMap networks; the fixture imports scenarios/osm/ once.
set(osm_set ${CMAKE_BINARY_DIR}/test-tmp/osm-set)
add_test(NAME tools.osm_set COMMAND bash ${PROJECT_SOURCE_DIR}/tools/make-scenarios.sh osm ${osm_set} 11 6)
set_tests_properties(tools.osm_set PROPERTIES FIXTURES_SETUP osm_set ENVIRONMENT SUMO_HOME=/usr/share/sumo)
bevsim_test(tools/osm_cli_test LIBS bevsim_tools FIXTURE osm_set)
target_compile_definitions(test_tools_osm_cli_test PRIVATE BEVSIM_OSM_SET="${osm_set}")

# Lane changes take time in every recording: a generated family, made once by this fixture.
set(family_set ${CMAKE_BINARY_DIR}/test-tmp/family-set)
# Not named tools.*: the runner's tests (sim.loop, which the asan preset runs) need it too.
add_test(NAME fixtures.family_set COMMAND bash ${PROJECT_SOURCE_DIR}/tools/make-scenarios.sh family ${family_set} 13 4)
set_tests_properties(fixtures.family_set PROPERTIES FIXTURES_SETUP family_set ENVIRONMENT SUMO_HOME=/usr/share/sumo)
bevsim_test(tools/lane_change_cli_test LIBS bevsim_tools FIXTURE family_set)
# The runner's tests drive one of the family's networks too (turns at junctions).
bevsim_test(sim/loop/runner_test LIBS bevsim_sim_loop bevsim_agent_plain FIXTURE family_set)
target_compile_definitions(test_sim_loop_runner_test PRIVATE BEVSIM_FAMILY_SET="${family_set}")
target_compile_definitions(test_tools_lane_change_cli_test PRIVATE BEVSIM_FAMILY_SET="${family_set}")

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

# libFuzzer targets and their short runs (ctest label `fuzz`), in a clang build with
# BEVSIM_BUILD_FUZZ (the `asan` preset).
if(BEVSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# The sanitizer build is for the unit tests and the fuzz targets: the end-to-end CLI tests
# (tests/tools/, SUMO-heavy, run on the release build) and the benchmarks are left out of its
# default build, which keeps CI's asan stage short. (ctest lists them as *_NOT_BUILT; the asan
# test preset skips those.)
if(BEVSIM_SANITIZE)
  get_property(bevsim_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS bevsim_test_targets)
    if(target MATCHES "^test_tools_|_bench$")
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()
