# The `bevsim` executable: one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB tools_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bevsim ${tools_sources})
target_link_libraries(bevsim PRIVATE bevsim_agent bevsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json
  yaml-cpp bevsim_options)
if(BEVSIM_WITH_MPI)
  target_link_libraries(bevsim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(bevsim PRIVATE BEVSIM_WITH_MPI=1)
endif()
