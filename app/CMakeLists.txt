# The tool kit every heed tool links: CLI11 command lines, nlohmann-json output, report
# tables, goals, statistics, stopwatches, host figures.
file(GLOB HEED_APP_COMMON_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
list(REMOVE_ITEM HEED_APP_COMMON_SRCS ${CMAKE_CURRENT_SOURCE_DIR}/common/allocation_counter.cpp)
add_library(heed_app_common STATIC ${HEED_APP_COMMON_SRCS})
target_include_directories(heed_app_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heed_app_common PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json heed_core
                      PRIVATE heed_warnings)
# The tools look for PREFIX/share/heed beside their PREFIX/bin (resource_dir.cpp): in the build
# tree that is a link to the source tree's resources, so no path is compiled into a binary.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/resources ${CMAKE_BINARY_DIR}/share/heed SYMBOLIC)

# Replaces the program's allocator entry points to count allocations: an object library, so
# that only the programs that ask for it (heed-bench, allocation tests) are counted.
add_library(heed_allocation_counter OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/common/allocation_counter.cpp)
target_include_directories(heed_allocation_counter PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heed_allocation_counter PRIVATE heed_warnings)

# Thin mains: app/<tool>/*.cpp builds the executable heed-<tool>.
file(GLOB HEED_APPS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${HEED_APPS})
  if(IS_DIRECTORY ${dir} AND NOT dir MATCHES "/common$" AND
     (HEED_BUILD_CONSOLE OR NOT dir MATCHES "/console$"))
    get_filename_component(tool ${dir} NAME)
    file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(srcs)
      add_executable(heed-${tool} ${srcs})
      target_link_libraries(heed-${tool} PRIVATE heed_warnings heed_app_common heed_robot heed_net heed_core)
      if(EXISTS ${dir}/link.cmake)
        include(${dir}/link.cmake)
      endif()
      # A tool that links the console (and so Qt) goes into the heed-console package, so that
      # the robot-side package (heed) needs no Qt (cmake/install.cmake).
      get_target_property(links heed-${tool} LINK_LIBRARIES)
      set(component tools)
      if(tool STREQUAL "console" OR links MATCHES "heed_console_app|Qt6::")
        set(component console)
      endif()
      install(TARGETS heed-${tool} RUNTIME DESTINATION bin COMPONENT ${component})  # beside PREFIX/share/heed
    endif()
  endif()
endforeach()
