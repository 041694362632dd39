# What `cmake --install` puts where, and the same data layout in the build tree, so that
# one lookup (cli/DataDir.cpp: FOOTMBS_DATA_FROM_BIN from the binary's own folder) serves
# the build tree and every installed copy, and no binary needs the source path.
#
#   bin/footmbs
#   share/footmbs/{schema,anatomy,loads}/   the schemas, the anatomy files, the default loads
#   share/doc/footmbs/                      README.md, docs/, reports/README.md
#   share/man/man1/footmbs.1.gz             from `footmbs --help` (cmake/ManPage.cmake)

# The build tree's share/footmbs links to the source folders: an edited anatomy or loads
# file is seen at once, as it was when the binary read them from the source tree.
set(FOOTMBS_STAGED_DATA_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/footmbs)
file(MAKE_DIRECTORY ${FOOTMBS_STAGED_DATA_DIR})
foreach(dir schema anatomy loads)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${dir} ${FOOTMBS_STAGED_DATA_DIR}/${dir} SYMBOLIC)
endforeach()

# Installing and packaging (cpack's preinstall step) take the binary and the man page as
# they are built (scripts/package-test builds just those two) instead of building every
# test and benchmark first, which would be most of the time a package takes.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS footmbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(data_dest ${CMAKE_INSTALL_DATADIR}/footmbs)
install(DIRECTORY schema/ DESTINATION ${data_dest}/schema FILES_MATCHING PATTERN "*.json")
install(DIRECTORY anatomy/ DESTINATION ${data_dest}/anatomy FILES_MATCHING PATTERN "*.json")
# loads/ also holds the loads library's sources: only its data files are installed.
file(GLOB loads_data CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/loads/*.json)
install(FILES ${loads_data} DESTINATION ${data_dest}/loads)

# The docs keep their folders, so the README's links to docs/ and reports/ still work.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
install(FILES reports/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/reports)

# The man page is generated from the built binary's --help and --version, so it can
# never disagree with them. help2man is a build dependency (scripts/setup).
find_program(HELP2MAN help2man REQUIRED)
set(man_page ${CMAKE_BINARY_DIR}/man/footmbs.1.gz)
add_custom_command(OUTPUT ${man_page}
  COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN} -DFOOTMBS=$<TARGET_FILE:footmbs> -DOUT=${man_page}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE} -P ${CMAKE_SOURCE_DIR}/cmake/ManPage.cmake
  DEPENDS footmbs ${CMAKE_SOURCE_DIR}/cmake/ManPage.cmake
  VERBATIM)
# Not part of a sanitizer build's `all`: nobody installs one, and its binary would run
# under the sanitizers' exit checks inside the build.
if(FOOTMBS_SANITIZE)
  add_custom_target(footmbs_man DEPENDS ${man_page})
else()
  add_custom_target(footmbs_man ALL DEPENDS ${man_page})
endif()
install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
