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
