heed_library(heed_core core)
target_link_libraries(heed_core PUBLIC ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads)
