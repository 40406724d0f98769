# OVERTAKE_SANITIZE=address,undefined (any -fsanitize= list): every target of the project is
# compiled and linked with these sanitizers, frames kept for readable reports, and UBSan made
# fatal (-fno-sanitize-recover) so that undefined behaviour fails the test that hits it.
# OVERTAKE_FUZZ=ON adds libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link, clang
# only) to every target; the fuzz executables themselves link -fsanitize=fuzzer (fuzz/).
# Flags apply to the whole build on purpose: a sanitizer must see every translation unit.
set(OVERTAKE_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(OVERTAKE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

if(OVERTAKE_SANITIZE)
  add_compile_options(-fsanitize=${OVERTAKE_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${OVERTAKE_SANITIZE})
  if(OVERTAKE_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(OVERTAKE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OVERTAKE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
