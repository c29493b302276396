
# Counts the pipeline's allocations with the allocation counter heed-bench uses.
if(TARGET robot_tst_pipeline_allocations)
  target_link_libraries(robot_tst_pipeline_allocations PRIVATE heed_allocation_counter)
endif()
# The second process of robot.tst_remote_agent: a Fixate Point behaviour hosted over the agent
# link for a robot in the test's process.
if(TARGET robot_tst_remote_agent)
  add_executable(robot_remote_agent_host ${CMAKE_CURRENT_LIST_DIR}/remote_agent_host.cpp)
  set_target_properties(robot_remote_agent_host PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(robot_remote_agent_host PRIVATE heed_warnings heed_robot)
  add_dependencies(robot_tst_remote_agent robot_remote_agent_host)
endif()
