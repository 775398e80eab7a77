# The `bevsim` executable: main.cpp plus one file per subcommand (cmd_*.cpp), each registering
# itself. Everything else in tools/ (workers, regression comparison, reports) is the
# bevsim_tools library, so that tests can call it directly.
file(GLOB tools_all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB tools_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
set(tools_lib_sources ${tools_all})
list(REMOVE_ITEM tools_lib_sources ${tools_commands} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(bevsim_tools STATIC ${tools_lib_sources})
target_link_libraries(bevsim_tools PUBLIC bevsim_agent bevsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp bevsim_options)

add_executable(bevsim main.cpp ${tools_commands})
target_link_libraries(bevsim PRIVATE bevsim_tools yaml-cpp bevsim_options)
if(BEVSIM_WITH_MPI)
  target_link_libraries(bevsim_tools PUBLIC MPI::MPI_CXX)
  target_compile_definitions(bevsim_tools PUBLIC BEVSIM_WITH_MPI=1)
endif()
