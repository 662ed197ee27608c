stringbed_add_tests(engine_unit_tests
  model/test_friction.cpp
  model/test_stiffness.cpp
  solver/test_membrane.cpp
  solver/test_symmetry.cpp
  solver/test_plan.cpp
  solver/test_condition.cpp
  solver/test_factorizations.cpp
  solver/test_in_plane_equilibrium.cpp
  solver/test_collapse.cpp)
target_link_libraries(engine_unit_tests PRIVATE stringbed_engine)
add_subdirectory(geometry)
