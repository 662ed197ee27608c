# The layering of the source tree, read from its #include lines: the engine includes nothing but
# itself, the standard library and Eigen; each sweeps/ folder includes only from the folders
# before it (sweeps/CMakeLists.txt).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout.includes
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.includes PROPERTIES LABELS layout)
