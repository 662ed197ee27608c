foreach(part config expand run table converge)
  add_subdirectory(${part})
endforeach()
