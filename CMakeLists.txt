cmake_minimum_required(VERSION 3.25)
project(heed VERSION 0.1.0 LANGUAGES CXX)

# heed: people detection, tracking and interest estimation for mobile robots.
option(HEED_BUILD_CONSOLE "Build the Qt operator console and widgets (robot builds need no Qt Widgets)" ON)
option(HEED_UNITY "Unity build of the libraries (faster clean builds)" OFF)
option(BUILD_TESTING "Build the Qt Test suites" ON)
set(HEED_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real test data (rgbd/, stereo/, mot/)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Sanitizer trees (scripts/test.sh --sanitize): every target of the tree is instrumented.
set(HEED_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread")
if(HEED_SANITIZE)
  add_compile_options(-fsanitize=${HEED_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HEED_SANITIZE})
endif()
# The libFuzzer tree (scripts/fuzz.sh, clang only): libraries instrumented for coverage, the
# harnesses of tests/fuzz linked with libFuzzer's main.
option(HEED_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)
if(HEED_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(heed_warnings INTERFACE)
target_compile_options(heed_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d objdetect videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(Protobuf REQUIRED)
find_package(CLI11 CONFIG REQUIRED)           # the tools' command lines (app/common)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # the tools' JSON output (app/common)
# Qt only for the Qt Test suites and the console: a headless build (robot, eval, bench, fuzzy
# with -DBUILD_TESTING=OFF -DHEED_BUILD_CONSOLE=OFF) needs no Qt at all.
set(HEED_QT_COMPONENTS)
if(BUILD_TESTING)
  list(APPEND HEED_QT_COMPONENTS Core Gui Test)
endif()
if(HEED_BUILD_CONSOLE)
  list(APPEND HEED_QT_COMPONENTS Core Gui Widgets)
endif()
if(HEED_QT_COMPONENTS)
  list(REMOVE_DUPLICATES HEED_QT_COMPONENTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS ${HEED_QT_COMPONENTS})
endif()

# Sources of a library: every .cpp below its folder (one main type per file).
function(heed_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)  # a layer not written yet still links
    file(WRITE ${CMAKE_BINARY_DIR}/${name}_empty.cpp "")
    set(srcs ${CMAKE_BINARY_DIR}/${name}_empty.cpp)
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  target_link_libraries(${name} PRIVATE heed_warnings)
  if(HEED_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(net)
add_subdirectory(robot)
if(HEED_BUILD_CONSOLE)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

include(cmake/install.cmake)  # install() of the tools and resources, CPack's Debian package

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)  # with tests/fuzz: the harnesses' regression runners
elseif(HEED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
