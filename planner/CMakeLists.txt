# bevsim_planner: pure math (Eigen only, no I/O, no SUMO).
file(GLOB planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bevsim_planner STATIC ${planner_sources})
target_link_libraries(bevsim_planner PUBLIC Eigen3::Eigen PRIVATE bevsim_options)
target_include_directories(bevsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
