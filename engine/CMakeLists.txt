# The numerical core: no JSON, no files.
add_library(stringbed_engine
  scene.cpp
  geometry/bed.cpp
  geometry/head.cpp
  geometry/presets.cpp
  geometry/locate.cpp
  model/friction.cpp
  model/stiffness.cpp
  solver/plan.cpp
  solver/mmatrix_lu.cpp
  solver/ordered_ldlt.cpp
  solver/result.cpp
  solver/load_path.cpp
  solver/simulate.cpp)
target_include_directories(stringbed_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stringbed_engine PUBLIC Eigen3::Eigen PRIVATE stringbed_warnings)
# Eigen must not start threads of its own: points run in parallel, each on one thread.
target_compile_definitions(stringbed_engine PUBLIC EIGEN_DONT_PARALLELIZE)
