target_sources(stringbed_sweeps PRIVATE
  prefix_scan.cpp
  shard.cpp
  manifest.cpp
  runner.cpp
  merge.cpp)
target_compile_definitions(stringbed_sweeps PRIVATE STRINGBED_VERSION="${PROJECT_VERSION}")
