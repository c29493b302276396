# heed-bench counts allocations per frame (app/common/allocation_counter.h).
target_link_libraries(heed-bench PRIVATE heed_allocation_counter)
# heed-bench console times the operator console itself: built with the console only.
if(HEED_BUILD_CONSOLE)
  target_sources(heed-bench PRIVATE ${dir}/console/bench_console.cpp)
  target_link_libraries(heed-bench PRIVATE heed_console_app)
endif()
