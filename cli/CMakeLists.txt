add_executable(footmbs
  main.cpp
  compile_command.cpp)
target_link_libraries(footmbs PRIVATE fmbs_model CLI11::CLI11)
