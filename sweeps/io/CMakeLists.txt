target_sources(stringbed_sweeps PRIVATE csv.cpp parse.cpp partial_file.cpp row.cpp)
