# Fault tests of the stringbed binary: SIGKILL and resume, SIGINT/SIGTERM, read-only and full
# file systems (see docs/reliability.md, "Interruptions and faults"). The cases that mount tmpfs
# need root; without it they report themselves skipped.
if(NOT TARGET stringbed)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# A sanitized tree runs a point many times slower: its fault tests take a sweep of a third of the
# points, still long enough to interrupt (sweep-sanitized.json says how long).
if(STRINGBED_SANITIZE)
  set(fault_sweep ${CMAKE_CURRENT_SOURCE_DIR}/sweep-sanitized.json)
else()
  set(fault_sweep ${CMAKE_CURRENT_SOURCE_DIR}/sweep.json)
endif()

set(fault_cases
  kill.resume_identical
  interrupt.sigint_keeps_rows
  output.unwritable
  output.full_disk
  output.full_disk_aside)
foreach(case IN LISTS fault_cases)
  add_test(NAME faults.${case}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/faults.py ${case}
                   $<TARGET_FILE:stringbed> ${fault_sweep})
  set_tests_properties(faults.${case} PROPERTIES LABELS faults TIMEOUT 180 SKIP_RETURN_CODE 77)
endforeach()
