foreach(part io config table run)
  add_subdirectory(${part})
endforeach()
