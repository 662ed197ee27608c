# Configs to scenes and points, the tables, the parallel runner. Each folder adds its sources to
# this one library, and includes only from the folders before it in this list:
#   io        the files a sweep reads and writes: CSV, the columns of its rows, files published whole
#   config    a config's text, schema and sweep; its points (Expansion) and their scenes
#   table     tables and comparisons computed from rows
#   run       the runner, resume, shards, merge and the manifest
#   converge  error against run time for one scene (uses io only)
add_library(stringbed_sweeps)
target_link_libraries(stringbed_sweeps
  PUBLIC stringbed_engine nlohmann_json::nlohmann_json
  PRIVATE stringbed_warnings TBB::tbb Threads::Threads)
target_compile_definitions(stringbed_sweeps PUBLIC JSON_DIAGNOSTICS=1)
foreach(part io config table run converge)
  add_subdirectory(${part})
endforeach()
