# ccache as the compiler launcher when the machine has it (scripts/install-deps.sh installs it;
# without it the build is the same, only rebuilds are slower). OVERTAKE_CCACHE=OFF, or a
# CMAKE_CXX_COMPILER_LAUNCHER of one's own, turns it off.
#
# base_dir is the source tree: ccache hashes the paths under it (sources, and build/ when it is
# inside) relative to the compiler's working folder, so that a copy of the tree at another path with the same layout
# (scripts/mutants.sh's build-mutants/src with its build/ inside) hits the checkout's objects
# instead of compiling everything again. Only the objects of test sources that embed an
# absolute path in a -D value (OVERTAKE_SOURCE_DIR, OVERTAKE_BINARY) miss.
option(OVERTAKE_CCACHE "Compile through ccache when it is installed" ON)
find_program(OVERTAKE_CCACHE_PROGRAM ccache)
if(OVERTAKE_CCACHE AND OVERTAKE_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Debian 12's ccache (4.7) takes its settings from the environment only, hence env.
  set(CMAKE_CXX_COMPILER_LAUNCHER env "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" "${OVERTAKE_CCACHE_PROGRAM}")
  message(STATUS "overtake: compiling through ccache (${OVERTAKE_CCACHE_PROGRAM}, base_dir ${PROJECT_SOURCE_DIR})")
endif()
