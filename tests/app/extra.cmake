# The heed-eval tests (tests/app) run the tool: build it first.
if(TARGET app_tst_heed_eval_run AND TARGET heed-eval)
  add_dependencies(app_tst_heed_eval_run heed-eval)
endif()
if(TARGET app_tst_heed_robot AND TARGET heed-robot)
  add_dependencies(app_tst_heed_robot heed-robot)
endif()
