# heed-eval's experiments live in app/eval/experiments/ (one file per table).
file(GLOB HEED_EVAL_EXPERIMENTS CONFIGURE_DEPENDS ${dir}/experiments/*.cpp)
target_sources(heed-eval PRIVATE ${HEED_EVAL_EXPERIMENTS})
