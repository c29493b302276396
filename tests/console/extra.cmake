# The console's end-to-end and background tests talk to a real heed-robot: build it first.
foreach(t console_tst_console_end_to_end console_tst_console_background)
  if(TARGET ${t} AND TARGET heed-robot)
    add_dependencies(${t} heed-robot)
  endif()
endforeach()
if(TARGET console_tst_console_bad_input AND TARGET heed-console)
  add_dependencies(console_tst_console_bad_input heed-console)
endif()
