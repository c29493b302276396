# heed-console: the Qt views (widgets/) and Qt's meta-object compiler for the bridge.
set_target_properties(heed-console PROPERTIES AUTOMOC ON)
target_link_libraries(heed-console PRIVATE heed_widgets Qt6::Widgets)
