# Every config in configs/reference/ and configs/paper/ runs and must reproduce its committed
# results (docs/tables.md). A new reference config is picked up on the next
# configure; its results come from tools/regenerate-references.sh.
if(NOT TARGET stringbed)
  return()
endif()

# configs/reference/NAME.json -> results/reference/NAME/, test reference.NAME;
# configs/paper/NAME.json -> results/reference/paper/NAME/, test reference.paper.NAME.
foreach(kind IN ITEMS reference paper)
  if(kind STREQUAL "reference")
    set(results ${PROJECT_SOURCE_DIR}/results/reference)
    set(prefix reference)
  else()
    set(results ${PROJECT_SOURCE_DIR}/results/reference/${kind})
    set(prefix reference.${kind})
  endif()
  file(GLOB configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/${kind}/*.json)
  foreach(config IN LISTS configs)
    get_filename_component(name ${config} NAME_WE)
    add_test(NAME ${prefix}.${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_reference.sh $<TARGET_FILE:stringbed> ${config} ${results}/${name})
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS reference TIMEOUT 300)
  endforeach()
endforeach()

# The committed numbers themselves, against closed forms (no binary needed).
add_test(NAME reference.closed_forms
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_closed_forms.sh ${PROJECT_SOURCE_DIR}/results/reference)
set_tests_properties(reference.closed_forms PROPERTIES LABELS reference)

# The committed results of the oblique specimen against a second implementation of the paper's
# scheme (numpy), which shares no code with the engine: nothing has a closed form there.
stringbed_find_python(stringbed_numpy_python "numpy")
add_test(NAME reference.paper_scheme_independent
  COMMAND ${stringbed_numpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_scheme.py
          ${PROJECT_SOURCE_DIR}/configs/reference/specimen-oblique.json
          ${PROJECT_SOURCE_DIR}/results/reference/specimen-oblique)
set_tests_properties(reference.paper_scheme_independent PROPERTIES LABELS reference TIMEOUT 120)
