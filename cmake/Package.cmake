# `cpack -G DEB` (run in the build tree): a Debian package of what cmake/Install.cmake
# installs, below /usr. The shared libraries the binary links (Simbody, libstdc++, ...)
# become dependencies through dpkg-shlibdeps, so the list follows the build instead of
# being kept by hand; gnuplot is declared here because the binary starts it as a program
# (reports/Gnuplot.cpp) and links nothing of it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME footmbs)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "compile anatomical foot models and cross-check them in independent dynamics engines")
set(CPACK_PACKAGE_DESCRIPTION
  "footmbs compiles anatomical measurements of a human foot, each with its unit and source,
into a multibody model in SI units, builds it in its own Articulated Body Algorithm, in
its own CRBA/RNEA and in Simbody, and in MuJoCo from the MJCF it exports, cross-checks
them under identical loads and reports what is wrong with a model and where. It exports
the model as MuJoCo MJCF and as URDF.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox | gnuplot")
# Debian requires a maintainer field; whoever publishes the package sets their own.
set(FOOTMBS_DEB_MAINTAINER "footmbs developers <footmbs@localhost>" CACHE STRING "Maintainer field of the .deb")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${FOOTMBS_DEB_MAINTAINER}")
# Only the tool: no component of the tests or benchmarks has install rules.
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
