# The fuzzylite agreement test links Debian's libfuzzylite (fuzzylite 6) as the oracle.
if(TARGET core_tst_fuzzylite_agreement)
  find_library(HEED_FUZZYLITE_LIBRARY NAMES fuzzylite)
  if(HEED_FUZZYLITE_LIBRARY)
    target_link_libraries(core_tst_fuzzylite_agreement PRIVATE ${HEED_FUZZYLITE_LIBRARY})
  else()
    message(WARNING "libfuzzylite not found: core.tst_fuzzylite_agreement will not link "
                    "(apt install libfuzzylite-dev)")
  endif()
endif()

# The heed-fuzzy CLI test (tests/app) runs the tool: build it first.
if(TARGET app_tst_heed_fuzzy AND TARGET heed-fuzzy)
  add_dependencies(app_tst_heed_fuzzy heed-fuzzy)
endif()

# Tests that assert "no allocation" count with the allocation counter heed-bench uses.
foreach(t core_tst_fuzzy_engine core_tst_interest_estimator core_tst_roi_resampler)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE heed_allocation_counter)
  endif()
endforeach()
