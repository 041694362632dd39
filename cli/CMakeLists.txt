add_executable(footmbs
  main.cpp
  compile_command.cpp
  loads_command.cpp
  diff_command.cpp
  dynamics_command.cpp
  ModelInput.cpp
  lint_command.cpp
  verify_command.cpp
  report_command.cpp
  loads_balance_command.cpp)
target_link_libraries(footmbs PRIVATE fmbs_model CLI11::CLI11)
target_link_libraries(footmbs PRIVATE fmbs_generator)
target_link_libraries(footmbs PRIVATE fmbs_reports)
target_link_libraries(footmbs PRIVATE fmbs_loads)
target_link_libraries(footmbs PRIVATE fmbs_aba fmbs_crba fmbs_simbody)
target_link_libraries(footmbs PRIVATE fmbs_verify fmbs_report_verify)
