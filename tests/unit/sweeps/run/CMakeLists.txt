stringbed_add_tests(test_sweeps_run
  test_shard.cpp
  test_prefix_scan.cpp
  test_runner.cpp
  test_resume.cpp
  test_merge.cpp
  test_manifest.cpp)
target_link_libraries(test_sweeps_run PRIVATE stringbed_sweeps)
