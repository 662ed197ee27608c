# Fuzzing the config loader (see docs/reliability.md, "Fuzzing").
#
# With STRINGBED_FUZZ (a tree configured with clang++): the libFuzzer target config_fuzz.
# Without it (the ordinary tree): the test fuzz.config, which configures and builds such a clang
# tree under ${CMAKE_BINARY_DIR}/fuzz-build and fuzzes for a bounded time; it fails when the
# fuzzer finds a crash and prints the reproducer.
if(STRINGBED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRINGBED_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # The target needs the config part of stringbed_sweeps only (of the file formats below it,
  # the column list of io/row.hpp, which is inline, and the number format of io/csv.cpp, which
  # messages use): compiling just that (not the runner, tables and convergence studies) keeps
  # the instrumented build short.
  # Their sources are taken from stringbed_sweeps, so a file added there is picked up here.
  get_target_property(sweeps_sources stringbed_sweeps SOURCES)
  list(FILTER sweeps_sources INCLUDE REGEX "/sweeps/(config/[^/]+|io/csv)\\.cpp$")
  add_library(stringbed_fuzz_config STATIC ${sweeps_sources})
  target_link_libraries(stringbed_fuzz_config
    PUBLIC stringbed_engine nlohmann_json::nlohmann_json PRIVATE stringbed_warnings TBB::tbb)
  target_compile_definitions(stringbed_fuzz_config PUBLIC JSON_DIAGNOSTICS=1)
  add_executable(config_fuzz config_fuzz.cpp)
  target_link_libraries(config_fuzz PRIVATE stringbed_fuzz_config stringbed_warnings)
  target_link_options(config_fuzz PRIVATE -fsanitize=fuzzer)
else()
  add_test(NAME fuzz.config
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.sh
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz-build 25)
  # Builds with two jobs, then fuzzes with two processes: give it the machine's two.
  set_tests_properties(fuzz.config PROPERTIES LABELS fuzz TIMEOUT 600 PROCESSORS 2
                       SKIP_RETURN_CODE 77)
endif()
