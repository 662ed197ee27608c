# STRINGBED_SANITIZE: a list such as "address;undefined" or "thread". Address and thread cannot
# run together, so asking for both is an error. STRINGBED_SANITIZE_OMIT lists checks to leave out
# of them (-fno-sanitize=...), such as "null;alignment".
set(STRINGBED_SANITIZE_OMIT "" CACHE STRING "Sanitizer checks to leave out, such as null;alignment")
if(STRINGBED_SANITIZE)
  if("address" IN_LIST STRINGBED_SANITIZE AND "thread" IN_LIST STRINGBED_SANITIZE)
    message(FATAL_ERROR "STRINGBED_SANITIZE: address and thread sanitizers cannot be combined")
  endif()
  list(JOIN STRINGBED_SANITIZE "," _stringbed_sanitizers)
  add_compile_options(-fsanitize=${_stringbed_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_stringbed_sanitizers})
  if(STRINGBED_SANITIZE_OMIT)
    list(JOIN STRINGBED_SANITIZE_OMIT "," _stringbed_omitted)
    add_compile_options(-fno-sanitize=${_stringbed_omitted})
  endif()
endif()
