target_sources(stringbed_sweeps PRIVATE aggregate.cpp compare.cpp)
