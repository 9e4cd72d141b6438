# Run at build time (cmake -P): writes OUT, a source file holding the git revision the tree is at,
# so that --version names the commit the tools were really built from, not the one CMake was
# configured at. configure_file rewrites OUT only when the revision changes, so an unchanged
# tree rebuilds nothing.
#   -DSOURCE_DIR=the tree  -DOUT=the file to write  -DTEMPLATE=build_revision.cpp.in
find_package(Git QUIET)
set(BUSBOY_GIT_REVISION "unknown")
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=7
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE revision
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
  if(status EQUAL 0 AND revision)
    set(BUSBOY_GIT_REVISION "${revision}")
  endif()
endif()
configure_file("${TEMPLATE}" "${OUT}" @ONLY)
