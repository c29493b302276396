# Install layout: the tools in PREFIX/bin, heed's resources in PREFIX/share/heed. The tools
# find their resources from their own path (app/common/resource_dir.cpp), so an install to any
# prefix runs from there; the two folder names below must stay as that lookup expects them.
set(HEED_INSTALL_BINDIR bin)
set(HEED_INSTALL_DATADIR share/heed)

# The tools themselves are installed where they are defined (app/CMakeLists.txt). The
# screenshots are the README's pictures, not something a tool reads: they go with the docs.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/ DESTINATION ${HEED_INSTALL_DATADIR}
        COMPONENT tools PATTERN screenshots EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/heed COMPONENT tools)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/screenshots DESTINATION share/doc/heed
        COMPONENT tools)

# `cpack -G DEB` in the build folder: two Debian packages. `heed` holds the robot-side tools
# (heed-robot, heed-eval, heed-fuzzy) and the resources and needs no Qt, so a robot installs
# it without a desktop; `heed-console` holds the tools that link Qt (heed-console, heed-bench,
# whose console benchmark renders the console) and depends on `heed`. The shared-library
# dependencies (OpenCV, ZeroMQ, protobuf, zstd, libstdc++, Qt) are computed per package by
# dpkg-shlibdeps (Debian package dpkg-dev); the files heed reads from other packages are
# declared by hand (core/common/system_files.h lists them).
set(CPACK_PACKAGE_NAME heed)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "people detection, tracking and interest estimation for mobile robots")
set(CPACK_PACKAGE_CONTACT "heed developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the tools without their symbol tables
set(CPACK_COMPONENTS_ALL tools)
if(HEED_BUILD_CONSOLE)
  list(APPEND CPACK_COMPONENTS_ALL console)
endif()
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME heed)
set(CPACK_DEBIAN_TOOLS_DESCRIPTION
    "people detection, tracking and interest estimation for mobile robots (robot server, tools)")
# The face verifier's cascades (heed-eval frame, the robot's perception).
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "opencv-data")
# Face photos of heed-bench's synthetic people; fuzzylite's example rule bases for heed-bench fuzzy.
set(CPACK_DEBIAN_TOOLS_PACKAGE_SUGGESTS "python-matplotlib-data | python3-skimage, fuzzylite")
set(CPACK_DEBIAN_CONSOLE_PACKAGE_NAME heed-console)
set(CPACK_DEBIAN_CONSOLE_DESCRIPTION
    "heed's operator console (Qt 6) and its benchmarks (heed-bench)")
set(CPACK_DEBIAN_CONSOLE_PACKAGE_DEPENDS "heed (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_CONSOLE_PACKAGE_SUGGESTS "python-matplotlib-data | python3-skimage, fuzzylite")
include(CPack)
