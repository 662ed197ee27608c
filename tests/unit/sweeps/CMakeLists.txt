foreach(part config expand run table)
  add_subdirectory(${part})
endforeach()
