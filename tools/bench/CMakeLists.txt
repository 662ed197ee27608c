# Benchmarks of the engine against its linear-algebra floor (docs/performance.md).
# Built only with -DSTRINGBED_BENCHMARKS=ON (the `bench` preset); never part of the test command.
find_package(benchmark REQUIRED)

add_executable(stringbed_bench
  bench_main.cpp
  la_unit.cpp
  orderings.cpp
  reference_scenes.cpp
  summary_table.cpp)
target_link_libraries(stringbed_bench PRIVATE stringbed_engine benchmark::benchmark stringbed_warnings)
