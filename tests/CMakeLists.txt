# One Qt Test executable per tests/<layer>/tst_<unit>.cpp, registered with CTest.
function(heed_add_tests layer)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/tst_*.cpp)
  foreach(src ${tests})
    get_filename_component(unit ${src} NAME_WE)
    set(target ${layer}_${unit})
    add_executable(${target} ${src})
    set_target_properties(${target} PROPERTIES AUTOMOC ON
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    target_link_libraries(${target} PRIVATE heed_warnings Qt6::Test ${ARGN})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
      HEED_SHARED_DATA="${HEED_SHARED_DATA}"
      HEED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      HEED_RESOURCES_DIR="${CMAKE_SOURCE_DIR}/resources"
      HEED_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_test(NAME ${layer}.${unit} COMMAND ${target})
    # Qt Test's watchdog (300 s by default) was seen to fire on an executable's total time
    # (tst_heed_eval_run under AddressSanitizer: 435 s in all, 13 s in the function it
    # stopped), so it is set just under CTest's own TIMEOUT, which stays the hang guard.
    set_tests_properties(${layer}.${unit} PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=590000" TIMEOUT 600
      LABELS ${layer})
  endforeach()
endfunction()

heed_add_tests(core heed_core)
heed_add_tests(net heed_net heed_core)
heed_add_tests(robot heed_robot heed_net heed_core)
heed_add_tests(app heed_robot heed_net heed_core)
if(HEED_BUILD_CONSOLE AND TARGET heed_widgets)
  heed_add_tests(widgets heed_widgets heed_core Qt6::Widgets)
endif()
if(HEED_BUILD_CONSOLE AND TARGET heed_console_app)
  heed_add_tests(console heed_console_app)
endif()

# Layer-specific extras (tests that are not a single Qt Test executable).
foreach(layer core net robot app widgets console)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${layer}/extra.cmake OPTIONAL)
endforeach()

# Tests with worker threads (ZeroMQ workers, the recorder, replay, agents, the robot server,
# heed-eval --jobs): scripts/test.sh --sanitize runs them under ThreadSanitizer (label
# "threaded"); heed_threaded_tests builds only what they need. app.tst_heed_eval_run's
# accuracy guards run single-threaded runs (over 10 min under TSan); its --jobs case is
# app.tst_heed_eval_jobs.
set(HEED_THREADED_TESTS net.tst_telemetry net.tst_commands net.tst_recorder robot.tst_agents
    robot.tst_skills robot.tst_remote_agent app.tst_heed_eval_jobs app.tst_heed_robot
    core.tst_fuzzy_edits)
add_custom_target(heed_threaded_tests)
foreach(t ${HEED_THREADED_TESTS})
  if(TEST ${t})
    set_property(TEST ${t} APPEND PROPERTY LABELS threaded)
    string(REPLACE "." "_" target ${t})
    add_dependencies(heed_threaded_tests ${target})
  endif()
endforeach()

# The libFuzzer harnesses' regression runners (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
