# The command-line tool: a thin shell over the sweeps library.
add_executable(stringbed
  main.cpp
  load.cpp
  run_command.cpp
  plan_command.cpp
  compare_command.cpp
  bed_command.cpp
  converge_command.cpp)
target_link_libraries(stringbed PRIVATE stringbed_sweeps CLI11::CLI11 TBB::tbb stringbed_warnings)
