# heed-console: main.cpp alone is the executable; the rest is heed_console_app, which the
# console's end-to-end test links too. Qt's meta-object compiler runs for the bridge.
file(GLOB HEED_CONSOLE_SRCS CONFIGURE_DEPENDS ${dir}/*.cpp)
list(REMOVE_ITEM HEED_CONSOLE_SRCS ${dir}/main.cpp)
add_library(heed_console_app STATIC ${HEED_CONSOLE_SRCS})
set_target_properties(heed_console_app PROPERTIES AUTOMOC ON)
target_include_directories(heed_console_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heed_console_app PUBLIC heed_app_common heed_widgets heed_robot heed_net heed_core Qt6::Widgets
                      PRIVATE heed_warnings)
set_property(TARGET heed-console PROPERTY SOURCES ${dir}/main.cpp)
target_link_libraries(heed-console PRIVATE heed_console_app)
