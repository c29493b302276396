# heed-bench counts allocations per frame (app/common/allocation_counter.h).
target_link_libraries(heed-bench PRIVATE heed_allocation_counter)
