# bevsim_planner: pure math (Eigen only, no I/O, no SUMO).
add_library(bevsim_planner STATIC limits.cpp min_jerk.cpp planner.cpp trajectory.cpp)
target_link_libraries(bevsim_planner PUBLIC Eigen3::Eigen PRIVATE bevsim_options)
target_include_directories(bevsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
