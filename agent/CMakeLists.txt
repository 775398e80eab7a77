# bevsim_agent: policies that need no torch (expert replay, constant velocity, IDM) and the
# dataset reader. bevsim_agent_gpt: everything that includes libtorch (gpt*.cpp, train*.cpp,
# torch*.cpp), kept to few translation units because each costs ~20 s to compile.
set(agent_dir ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB agent_all CONFIGURE_DEPENDS ${agent_dir}/*.cpp)
file(GLOB agent_gpt CONFIGURE_DEPENDS ${agent_dir}/gpt*.cpp ${agent_dir}/train*.cpp ${agent_dir}/torch*.cpp)
set(agent_plain ${agent_all})
list(REMOVE_ITEM agent_plain ${agent_gpt} "")

add_library(bevsim_agent INTERFACE)
if(agent_plain)
  add_library(bevsim_agent_plain STATIC ${agent_plain})
  target_link_libraries(bevsim_agent_plain PUBLIC bevsim_sim PRIVATE bevsim_options)
  target_link_libraries(bevsim_agent INTERFACE bevsim_agent_plain)
endif()
if(agent_gpt AND BEVSIM_WITH_TORCH)
  add_library(bevsim_agent_gpt STATIC ${agent_gpt})
  target_link_libraries(bevsim_agent_gpt PUBLIC bevsim_sim ${TORCH_LIBRARIES} PRIVATE bevsim_options)
  target_link_libraries(bevsim_agent_gpt PRIVATE yaml-cpp nlohmann_json::nlohmann_json)  # gpt_config.cpp
  if(TARGET bevsim_agent_plain)
    target_link_libraries(bevsim_agent_gpt PUBLIC bevsim_agent_plain)
  endif()
  target_link_libraries(bevsim_agent INTERFACE bevsim_agent_gpt)
  target_compile_definitions(bevsim_agent INTERFACE BEVSIM_HAVE_GPT=1)
endif()
