# bevsim_agent: the policies and the dataset, in two libraries so that torch stays in as few
# translation units as possible (each costs ~20 s to compile):
#   bevsim_agent_plain  expert replay, constant velocity, IDM, the dataset, the GPT's config and
#                       checkpoint container (no torch)
#   bevsim_agent_gpt    the network (gpt_net.hpp) in gpt_model.cpp and gpt_trainer.cpp, and the
#                       GPT policy; the only code that includes libtorch
add_library(bevsim_agent INTERFACE)

add_library(bevsim_agent_plain STATIC
  baselines.cpp idm_policy.cpp dataset.cpp gpt_config.cpp checkpoint.cpp prediction.cpp
  model_input.cpp)
target_link_libraries(bevsim_agent_plain PUBLIC bevsim_sim
  PRIVATE bevsim_options yaml-cpp nlohmann_json::nlohmann_json)
target_link_libraries(bevsim_agent INTERFACE bevsim_agent_plain)

if(BEVSIM_WITH_TORCH)
  add_library(bevsim_agent_gpt STATIC gpt_model.cpp gpt_trainer.cpp gpt_policy.cpp)
  target_link_libraries(bevsim_agent_gpt PUBLIC bevsim_agent_plain ${TORCH_LIBRARIES}
    PRIVATE bevsim_options)
  target_link_libraries(bevsim_agent INTERFACE bevsim_agent_gpt)
  target_compile_definitions(bevsim_agent INTERFACE BEVSIM_HAVE_GPT=1)
endif()
