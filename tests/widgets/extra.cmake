# widgets_gallery: renders every view with real data (the five-people RGB-D frame through the
# perception pipeline, and the simulator's interest scenario) into PNG files, to look at what an
# operator sees. Not a test.
if(TARGET heed_widgets)
  add_executable(widgets_gallery ${CMAKE_CURRENT_LIST_DIR}/widgets_gallery.cpp)
  set_target_properties(widgets_gallery PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(widgets_gallery PRIVATE heed_warnings heed_widgets heed_robot)
  target_include_directories(widgets_gallery PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(widgets_gallery PRIVATE HEED_SHARED_DATA="${HEED_SHARED_DATA}"
    HEED_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HEED_RESOURCES_DIR="${CMAKE_SOURCE_DIR}/resources")
endif()
