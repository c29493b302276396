# net: the official TypeScript MCAP reader (@mcap/core from npm) must read heed recordings.
# net.tst_recorder writes the session (and what it wrote, as JSON); net.mcap_js checks it.
# Reported as skipped (exit 77) when node/npm are missing or the packages cannot be installed.
set(HEED_MCAP_JS_DIR ${CMAKE_BINARY_DIR}/tests/net_mcap_js)
add_test(NAME net.mcap_js
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js/run_check.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js ${HEED_MCAP_JS_DIR}/node
          ${HEED_MCAP_JS_DIR}/session.mcap ${HEED_MCAP_JS_DIR}/session.expected.json)
set_tests_properties(net.mcap_js PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS net FIXTURES_REQUIRED heed_mcap_session
  RESOURCE_LOCK heed_mcap_js_node)
if(TEST net.tst_recorder)
  set_tests_properties(net.tst_recorder PROPERTIES FIXTURES_SETUP heed_mcap_session)
endif()

# The simulator's interest scenario recorded by heed-eval run --record, re-run through
# perception by heed-eval replay (identical tracks = exit 0), and read by @mcap/core with the
# channel list and counts this project's reader reported (replay --json "channels").
if(TARGET heed-eval)
  set(HEED_INTEREST_MCAP ${HEED_MCAP_JS_DIR}/interest.mcap)
  add_test(NAME net.eval_interest_record
    COMMAND sh -c "mkdir -p \"$(dirname \"$2\")\" && \"$1\" run interest --quick --record \"$2\"" sh
            $<TARGET_FILE:heed-eval> ${HEED_INTEREST_MCAP})
  set_tests_properties(net.eval_interest_record PROPERTIES
    TIMEOUT 900 LABELS net FIXTURES_SETUP heed_interest_recording)
  add_test(NAME net.eval_interest_replay
    COMMAND sh -c "\"$1\" replay \"$2\" --scenario interest --json > \"$2.replay.json\"" sh
            $<TARGET_FILE:heed-eval> ${HEED_INTEREST_MCAP})
  set_tests_properties(net.eval_interest_replay PROPERTIES
    TIMEOUT 900 LABELS net FIXTURES_REQUIRED heed_interest_recording
    FIXTURES_SETUP heed_interest_replay)
  add_test(NAME net.mcap_js_interest
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js/run_check.sh
            ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js ${HEED_MCAP_JS_DIR}/node
            ${HEED_INTEREST_MCAP} ${HEED_INTEREST_MCAP}.replay.json)
  set_tests_properties(net.mcap_js_interest PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS net RESOURCE_LOCK heed_mcap_js_node
    FIXTURES_REQUIRED "heed_interest_recording;heed_interest_replay")
endif()
