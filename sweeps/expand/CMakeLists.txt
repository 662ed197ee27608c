set(expand_sources axis_values.cpp expand.cpp range.cpp)
target_sources(stringbed_sweeps PRIVATE ${expand_sources})

# GCC 12's false positives from inlined libstdc++ and nlohmann_json: see ../config/CMakeLists.txt.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND NOT (CMAKE_UNITY_BUILD AND NOT STRINGBED_WERROR))
  set_source_files_properties(${expand_sources} DIRECTORY ${PROJECT_SOURCE_DIR}/sweeps
    PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds;-Wno-restrict;-Wno-null-dereference")
endif()
