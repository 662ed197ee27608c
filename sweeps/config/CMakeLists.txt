# The schema is compiled into the library, so the binary validates configs without the file.
set(schema_file ${PROJECT_SOURCE_DIR}/configs/schema/stringbed.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${schema_file})
file(READ ${schema_file} STRINGBED_SCHEMA_TEXT)
configure_file(schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp @ONLY)

set(config_sources
  axis_values.cpp
  bed_shapes.cpp
  config.cpp
  default_config.cpp
  dotted_path.cpp
  expand.cpp
  hash.cpp
  json_text.cpp
  range.cpp
  schema.cpp
  sweep_spec.cpp
  to_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp)
target_sources(stringbed_sweeps PRIVATE ${config_sources})

# GCC 12 at -O2/-O3 reports -Warray-bounds, -Wrestrict and -Wnull-dereference from inside
# libstdc++ and nlohmann_json inlined into these files (GCC PR 105329, 106199); they are false
# positives that -Werror would turn into a broken build. A unity build without -Werror (the
# sanitizer trees) leaves them out: a file with options of its own is not batched.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND NOT (CMAKE_UNITY_BUILD AND NOT STRINGBED_WERROR))
  set_source_files_properties(${config_sources} DIRECTORY ${PROJECT_SOURCE_DIR}/sweeps
    PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds;-Wno-restrict;-Wno-null-dereference")
endif()
