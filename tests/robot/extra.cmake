
# Counts the pipeline's allocations with the allocation counter heed-bench uses.
if(TARGET robot_tst_pipeline_allocations)
  target_link_libraries(robot_tst_pipeline_allocations PRIVATE heed_allocation_counter)
endif()
