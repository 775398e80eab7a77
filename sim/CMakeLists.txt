# bevsim_sim is made of component libraries, one per subfolder, each with an explicit source
# list, so that a change in one part (say the rasterizer) does not rebuild or relink the others.
# bevsim_sim links them all. Which component may include which is written in docs/DESIGN.md
# ("Components of sim/") and checked by tools/check-components.sh (a ctest test).
#
#   world : value types, road map, scenario files, event queue, policy interface, results, I/O
#   sumo  : the SUMO bridge; the only code that includes libsumo/libtraci
#   bev   : BEV and experience rasterizer (OpenCV)
#   score : Box2D scorer and the paper's metrics; the only code that includes Box2D
#   log   : SQLite driving logs; the only code that includes SQLite
#   loop  : the closed-loop runner (planner + policy + SUMO + scoring)

function(bevsim_sim_component name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  list(TRANSFORM arg_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(bevsim_sim_${name} STATIC ${arg_SOURCES})
  target_link_libraries(bevsim_sim_${name} PUBLIC ${arg_PUBLIC_DEPS}
                        PRIVATE bevsim_options ${arg_PRIVATE_DEPS})
  target_include_directories(bevsim_sim_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(bevsim_sim INTERFACE bevsim_sim_${name})
endfunction()

add_library(bevsim_sim INTERFACE)

bevsim_sim_component(world
  SOURCES world.cpp route.cpp events.cpp io.cpp policy.cpp results.cpp scenario.cpp
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
bevsim_sim_component(sumo
  SOURCES libsumo_world.cpp libtraci_world.cpp
  PUBLIC_DEPS bevsim_sim_world
  PRIVATE_DEPS SUMO::libsumocpp SUMO::libtracicpp)
bevsim_sim_component(bev
  SOURCES rasterizer.cpp kernels.cpp
  PUBLIC_DEPS bevsim_sim_world ${OpenCV_LIBS})
bevsim_sim_component(score
  SOURCES scorer.cpp behaviour.cpp box2d_geometry.cpp metrics.cpp
  PUBLIC_DEPS bevsim_sim_world
  PRIVATE_DEPS box2d::box2d)
bevsim_sim_component(log
  SOURCES schema.cpp writer.cpp reader.cpp summary.cpp
  PUBLIC_DEPS bevsim_sim_world
  PRIVATE_DEPS SQLite::SQLite3)
bevsim_sim_component(loop
  SOURCES runner.cpp
  PUBLIC_DEPS bevsim_sim_world bevsim_sim_sumo bevsim_sim_score bevsim_planner)
