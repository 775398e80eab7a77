# bevsim_sim is made of components, each a static library, so that a change in one part
# (say the rasterizer) does not rebuild or relink the others. bevsim_sim links them all.
#   core  : world types, road map, scenarios, SUMO bridge, event loop, policy interface, I/O
#   bev   : bev*.cpp      BEV and experience rasterizer (OpenCV)
#   score : score*.cpp metrics*.cpp   Box2D scorer and the paper's metrics
#   log   : log*.cpp      SQLite driving logs
#   loop  : loop*.cpp     closed-loop runner (planner + policies + scoring)
set(sim_dir ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB sim_all CONFIGURE_DEPENDS ${sim_dir}/*.cpp)
file(GLOB sim_bev CONFIGURE_DEPENDS ${sim_dir}/bev*.cpp)
file(GLOB sim_score CONFIGURE_DEPENDS ${sim_dir}/score*.cpp ${sim_dir}/metrics*.cpp)
file(GLOB sim_log CONFIGURE_DEPENDS ${sim_dir}/log*.cpp)
file(GLOB sim_loop CONFIGURE_DEPENDS ${sim_dir}/loop*.cpp)
set(sim_core ${sim_all})
list(REMOVE_ITEM sim_core ${sim_bev} ${sim_score} ${sim_log} ${sim_loop} "")

add_library(bevsim_sim_core STATIC ${sim_core})
target_link_libraries(bevsim_sim_core
  PUBLIC bevsim_planner Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE bevsim_options SUMO::libsumocpp SUMO::libtracicpp yaml-cpp)
target_include_directories(bevsim_sim_core PUBLIC ${PROJECT_SOURCE_DIR})

add_library(bevsim_sim INTERFACE)
target_link_libraries(bevsim_sim INTERFACE bevsim_sim_core)

# bevsim_sim_component(NAME <sources> DEPS <libs>): only built once its sources exist.
function(bevsim_sim_component name)
  cmake_parse_arguments(arg "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT arg_SOURCES)
    return()
  endif()
  add_library(bevsim_sim_${name} STATIC ${arg_SOURCES})
  target_link_libraries(bevsim_sim_${name} PUBLIC bevsim_sim_core ${arg_DEPS} PRIVATE bevsim_options)
  target_link_libraries(bevsim_sim INTERFACE bevsim_sim_${name})
endfunction()

bevsim_sim_component(bev SOURCES ${sim_bev} DEPS ${OpenCV_LIBS})
bevsim_sim_component(score SOURCES ${sim_score} DEPS box2d::box2d)
bevsim_sim_component(log SOURCES ${sim_log} DEPS SQLite::SQLite3)
set(loop_deps bevsim_planner)
foreach(part bev score log)
  if(TARGET bevsim_sim_${part})
    list(APPEND loop_deps bevsim_sim_${part})
  endif()
endforeach()
bevsim_sim_component(loop SOURCES ${sim_loop} DEPS ${loop_deps})
