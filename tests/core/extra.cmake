# The fuzzylite agreement tests link Debian's libfuzzylite (fuzzylite 6) as the oracle.
find_library(HEED_FUZZYLITE_LIBRARY NAMES fuzzylite)
foreach(t core_tst_fuzzylite_agreement core_tst_fuzzylite_examples core_tst_fuzzylite_parts
    core_tst_fis_import)
  if(TARGET ${t})
    if(HEED_FUZZYLITE_LIBRARY)
      target_link_libraries(${t} PRIVATE ${HEED_FUZZYLITE_LIBRARY})
    else()
      message(WARNING "libfuzzylite not found: ${t} will not link (apt install libfuzzylite-dev)")
    endif()
  endif()
endforeach()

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
