stringbed_add_tests(test_sweeps_config
  test_json_text.cpp
  test_schema.cpp
  test_load_config.cpp
  test_to_scene.cpp
  test_bed_shapes.cpp
  test_range.cpp
  test_axis_values.cpp
  test_expand.cpp)
target_link_libraries(test_sweeps_config PRIVATE stringbed_sweeps)
# GCC 12's false positives from inlined libstdc++ and nlohmann_json: see sweeps/config/CMakeLists.txt.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(test_sweeps_config PRIVATE -Wno-array-bounds -Wno-restrict -Wno-null-dereference)
endif()
