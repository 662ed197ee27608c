foreach(part io config table run converge)
  add_subdirectory(${part})
endforeach()
