# net: the official TypeScript MCAP reader (@mcap/core from npm) must read heed recordings.
# net.tst_recorder writes the session (and what it wrote, as JSON); net.mcap_js checks it.
# Reported as skipped (exit 77) when node/npm are missing or the packages cannot be installed.
set(HEED_MCAP_JS_DIR ${CMAKE_BINARY_DIR}/tests/net_mcap_js)
add_test(NAME net.mcap_js
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js/run_check.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/net/mcap_js ${HEED_MCAP_JS_DIR}/node
          ${HEED_MCAP_JS_DIR}/session.mcap ${HEED_MCAP_JS_DIR}/session.expected.json)
set_tests_properties(net.mcap_js PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS net FIXTURES_REQUIRED heed_mcap_session)
if(TEST net.tst_recorder)
  set_tests_properties(net.tst_recorder PROPERTIES FIXTURES_SETUP heed_mcap_session)
endif()
