# Install layout: the tools in PREFIX/bin, heed's resources in PREFIX/share/heed. The tools
# find their resources from their own path (app/common/resource_dir.cpp), so an install to any
# prefix runs from there; the two folder names below must stay as that lookup expects them.
set(HEED_INSTALL_BINDIR bin)
set(HEED_INSTALL_DATADIR share/heed)

# The tools themselves are installed where they are defined (app/CMakeLists.txt). The
# screenshots are the README's pictures, not something a tool reads: they go with the docs.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/ DESTINATION ${HEED_INSTALL_DATADIR}
        PATTERN screenshots EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/heed)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/screenshots DESTINATION share/doc/heed)

# `cpack -G DEB` in the build folder: one Debian package of the tools and resources. The
# shared-library dependencies (OpenCV, ZeroMQ, protobuf, zstd, libstdc++, Qt with the console)
# are computed by dpkg-shlibdeps (Debian package dpkg-dev); the files heed reads from other
# packages are declared by hand (core/common/system_files.h lists them).
set(CPACK_PACKAGE_NAME heed)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "people detection, tracking and interest estimation for mobile robots")
set(CPACK_PACKAGE_CONTACT "heed developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the tools without their symbol tables
# The face verifier's cascades (heed-eval frame, the robot's perception).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "opencv-data")
# Face photos of heed-bench's synthetic people; fuzzylite's example rule bases for heed-bench fuzzy.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python-matplotlib-data | python3-skimage, fuzzylite")
include(CPack)
