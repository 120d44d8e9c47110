# The `doc` target: the module's Doxygen reference, pages and tutorials as HTML in <build>/doc/html,
# with Debian's doxygen (and bibtex, for @cite). Any Doxygen warning fails it (WARN_AS_ERROR), so
# CI fails on an undocumented symbol, a broken @ref or @cite, or a missing image. Not part of ALL:
#
#   cmake --build build --target doc
find_package(Doxygen QUIET)
find_program(BEEM_BIBTEX_EXECUTABLE bibtex)
set(BEEM_DOC_OUTPUT_DIR ${CMAKE_BINARY_DIR}/doc)
if(NOT DOXYGEN_FOUND OR NOT BEEM_BIBTEX_EXECUTABLE)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "doc: needs doxygen and bibtex (scripts/setup.sh installs both)"
    COMMAND ${CMAKE_COMMAND} -E false)
  return()
endif()

# Tutorials quote sample sources with @snippet / @include.
set(BEEM_DOC_EXAMPLE_PATH)
foreach(_dir ${BEEM_MODULE_DIR}/samples ${CMAKE_SOURCE_DIR}/samples)
  if(EXISTS ${_dir})
    string(APPEND BEEM_DOC_EXAMPLE_PATH " ${_dir}")
  endif()
endforeach()
configure_file(${CMAKE_SOURCE_DIR}/cmake/doxygen/Doxyfile.in ${BEEM_DOC_OUTPUT_DIR}/Doxyfile @ONLY)

# bibtex looks for doxygen's style and the copied .bib in the working directory; without TeX Live's
# texmf.cnf (only texlive-binaries installed) its search path is empty, so it is given ".".
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E env BSTINPUTS=.: BIBINPUTS=.: ${DOXYGEN_EXECUTABLE} ${BEEM_DOC_OUTPUT_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -E echo "doc: ${BEEM_DOC_OUTPUT_DIR}/html/index.html"
  WORKING_DIRECTORY ${BEEM_DOC_OUTPUT_DIR}
  COMMENT "Doxygen: the beem reference, pages and tutorials"
  VERBATIM)
