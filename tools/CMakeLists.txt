# The `bevsim` executable: main.cpp plus one file per subcommand (cmd_*.cpp), each registering
# itself. The rest of tools/ is the bevsim_tools library, so that tests can call it directly:
# worker processes, regression comparison, recording, MPI, and the report (tools/report/: the
# model of the report, then one writer per format).
add_library(bevsim_tools STATIC
  common.cpp mpi.cpp record.cpp regress.cpp training.cpp workers.cpp
  report/inputs.cpp report/tables.cpp report/parts.cpp report/markdown.cpp report/html.cpp
  report/pictures.cpp report/report.cpp)
target_link_libraries(bevsim_tools PUBLIC bevsim_agent bevsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp bevsim_options)

add_executable(bevsim main.cpp
  cmd_eval_open.cpp cmd_logs.cpp cmd_plan.cpp cmd_record.cpp cmd_regress.cpp cmd_render.cpp
  cmd_report.cpp cmd_run.cpp)
if(TARGET bevsim_agent_gpt)
  # without libtorch there are no `train`, `finetune` and `predict` commands
  target_sources(bevsim PRIVATE cmd_finetune.cpp cmd_train.cpp cmd_predict.cpp)
endif()
target_link_libraries(bevsim PRIVATE bevsim_tools yaml-cpp bevsim_options)
if(BEVSIM_WITH_MPI)
  target_link_libraries(bevsim_tools PUBLIC MPI::MPI_CXX)
  target_compile_definitions(bevsim_tools PUBLIC BEVSIM_WITH_MPI=1)
endif()
