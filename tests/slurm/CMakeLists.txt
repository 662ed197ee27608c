# A sweep run as a Slurm job array plus a dependent merge on a real single-node cluster that the
# test starts and stops itself (munged, slurmctld, slurmd; needs root). See docs/slurm.md.
# Without the stringbed target the test still runs, and fails saying the binary is missing.
if(TARGET stringbed)
  set(stringbed_binary $<TARGET_FILE:stringbed>)
else()
  set(stringbed_binary ${PROJECT_BINARY_DIR}/tools/stringbed/stringbed)
endif()

add_test(NAME slurm.array_and_merge
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/array_and_merge.sh
          ${stringbed_binary}
          ${CMAKE_CURRENT_SOURCE_DIR}/sweep.json
          ${PROJECT_SOURCE_DIR}/tools/slurm/submit.sh)
set_tests_properties(slurm.array_and_merge PROPERTIES TIMEOUT 240 LABELS slurm SKIP_RETURN_CODE 77)

# submit.sh's own checks, against stand-ins for sbatch and scontrol: no cluster needed.
add_test(NAME slurm.submit_checks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/submit_checks.sh
          ${PROJECT_SOURCE_DIR}/tools/slurm/submit.sh
          ${stringbed_binary}
          ${CMAKE_CURRENT_SOURCE_DIR}/sweep.json)
set_tests_properties(slurm.submit_checks PROPERTIES TIMEOUT 60 LABELS slurm)
