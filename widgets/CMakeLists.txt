# heed_widgets: the console's views and view models, fed plain values (core types and net's
# plain message structs). heed_net is linked for those structs only: no sockets here.
file(GLOB_RECURSE HEED_WIDGET_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HEED_WIDGET_SRCS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Charts)
  heed_library(heed_widgets widgets)
  set_target_properties(heed_widgets PROPERTIES AUTOMOC ON)
  target_link_libraries(heed_widgets PUBLIC heed_core heed_net Qt6::Widgets Qt6::Charts)
endif()
