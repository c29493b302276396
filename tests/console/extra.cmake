# The console's end-to-end test talks to a real heed-robot: build it first.
if(TARGET console_tst_console_end_to_end AND TARGET heed-robot)
  add_dependencies(console_tst_console_end_to_end heed-robot)
endif()
if(TARGET console_tst_console_bad_input AND TARGET heed-console)
  add_dependencies(console_tst_console_bad_input heed-console)
endif()
