include(doctest)

# The test code is compiled with less optimization than the build type's: the libraries it drives
# keep theirs, and the suite builds faster (test_manifest.cpp: 10.3 s of CPU at -O1 against 14.6 s
# at -O3). A Debug tree keeps -O0; the address-sanitized tree passes -O0
# (tests/sanitizers/run_sanitized.sh).
set(STRINGBED_TEST_OPTIMIZATION "-O1" CACHE STRING
    "One optimization flag for the test code (not for the libraries it tests) outside Debug builds")
function(stringbed_test_optimization target)
  target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:${STRINGBED_TEST_OPTIMIZATION}>)
endfunction()

add_library(stringbed_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(stringbed_doctest_main PUBLIC doctest::doctest)
stringbed_test_optimization(stringbed_doctest_main)

# One doctest executable per test kind and area, each test case registered with CTest.
function(stringbed_add_tests name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:stringbed_doctest_main>)
  target_link_libraries(${name} PRIVATE doctest::doctest stringbed_warnings)
  stringbed_test_optimization(${name})
  set_property(GLOBAL APPEND PROPERTY STRINGBED_DOCTEST_PROGRAMS ${name})
  target_compile_definitions(${name} PRIVATE STRINGBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A name the filter does not match (ctest splits a name at ';') would run no test case and pass.
  doctest_discover_tests(${name} ADD_LABELS 1
    PROPERTIES FAIL_REGULAR_EXPRESSION "test cases: *0 [|]")
endfunction()

# Debian's python3 packages (python3-numpy, python3-matplotlib) are installed for /usr/bin/python3;
# a python3 found earlier in PATH (a virtualenv, pyenv) may lack them. Sets VAR to the first
# interpreter that imports MODULES (e.g. "matplotlib, numpy"), or to python3 with a warning, so
# that the tests that need them fail on the missing module (tools/setup.sh installs it).
function(stringbed_find_python var modules)
  find_program(stringbed_path_python3 NAMES python3)
  foreach(candidate /usr/bin/python3 ${stringbed_path_python3})
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import ${modules}" RESULT_VARIABLE imports OUTPUT_QUIET ERROR_QUIET)
      if(imports EQUAL 0)
        set(${var} "${candidate}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  message(WARNING "no python3 imports ${modules}: the tests that need them will fail (run tools/setup.sh)")
  set(${var} python3 PARENT_SCOPE)
endfunction()

add_subdirectory(unit)
add_subdirectory(convergence)
foreach(kind layout cli schema reference stability bad_inputs faults slurm plot fuzz sanitizers)
  add_subdirectory(${kind})
endforeach()

# The doctest programs' paths, one a line, for the address-sanitized tree, which runs each whole
# (a multi-config tree gets one file per configuration).
get_property(programs GLOBAL PROPERTY STRINGBED_DOCTEST_PROGRAMS)
list(TRANSFORM programs REPLACE "(.+)" "$<TARGET_FILE:\\1>")
list(JOIN programs "\n" lines)
get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(multi_config)
  set(programs_file doctest-programs-$<CONFIG>.txt)
else()
  set(programs_file doctest-programs.txt)
endif()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/tests/${programs_file} CONTENT "${lines}\n")
