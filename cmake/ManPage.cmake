# cmake -P script (cmake/Install.cmake): the man page footmbs(1) from the built binary's
# --help and --version, written as OUT (gzip -9n, as Debian ships man pages) with the
# plain troff beside it for tests to read.
#
#   -DHELP2MAN=... -DFOOTMBS=... -DOUT=... -DSOURCE_DIR=... -DGIT=...
#
# help2man turns the "Exit status:" block of --help into a sub-section; packagers and
# man(7) expect an EXIT STATUS section, so it is promoted to one. Its place, after
# OPTIONS and before ENVIRONMENT, is the one man-pages(7) gives it.
#
# The page's date is the commit's, not today's, so that the same commit gives the same
# page (SOURCE_DATE_EPOCH, as reproducible-builds.org defines it; a packager's own value
# wins).
if(NOT DEFINED ENV{SOURCE_DATE_EPOCH} AND GIT)
  execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" log -1 --format=%ct
                  OUTPUT_VARIABLE epoch OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0 AND epoch MATCHES "^[0-9]+$")
    set(ENV{SOURCE_DATE_EPOCH} "${epoch}")
  endif()
endif()

# The version alone, from the first line of --version: help2man would append the rest
# (commit, libraries) to the last section of the page, which is not where they belong
# and would make the page differ from one commit to the next.
execute_process(COMMAND "${FOOTMBS}" --version OUTPUT_VARIABLE version_text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT version_text MATCHES "^footmbs ([^\n]+)")
  message(FATAL_ERROR "${FOOTMBS} --version: expected \"footmbs VERSION\" on the first line")
endif()
set(version "${CMAKE_MATCH_1}")

string(REGEX REPLACE "\\.gz$" "" troff "${OUT}")
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
execute_process(COMMAND "${HELP2MAN}" --no-info --section=1 "--version-string=${version}"
                        "--name=compile anatomical foot models and cross-check them in independent dynamics engines"
                        "--output=${troff}" "${FOOTMBS}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${FOOTMBS}")
endif()

file(READ "${troff}" page)
string(FIND "${page}" ".SS \"Exit status:\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${troff}: no \"Exit status:\" block in `footmbs --help` to make the EXIT STATUS section of")
endif()
string(REPLACE ".SS \"Exit status:\"" ".SH \"EXIT STATUS\"" page "${page}")
file(WRITE "${troff}" "${page}")

execute_process(COMMAND gzip -9 -n -c "${troff}" OUTPUT_FILE "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${troff}")
endif()
