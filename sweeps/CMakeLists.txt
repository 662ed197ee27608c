# Configs to scenes, sweep expansion, the parallel runner and the tables. Each folder adds its
# sources to this one library.
add_library(stringbed_sweeps)
target_link_libraries(stringbed_sweeps
  PUBLIC stringbed_engine nlohmann_json::nlohmann_json
  PRIVATE stringbed_warnings TBB::tbb Threads::Threads)
target_compile_definitions(stringbed_sweeps PUBLIC JSON_DIAGNOSTICS=1)
foreach(part config expand run table converge)
  add_subdirectory(${part})
endforeach()
