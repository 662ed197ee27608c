# The stringbed binary end to end: each case of cli_test.sh is one CTest test.
set(cli_cases
  version_and_plan
  run_default
  bad_config_writes_nothing
  failed_points_exit_1
  set_overrides
  refuse_existing_output
  unwritable_output
  disk_full_midway
  interrupt_and_resume
  shard_and_merge
  shard_from_slurm
  bed_of_head_map
  compare_errors)
foreach(case IN LISTS cli_cases)
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:stringbed>)
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
