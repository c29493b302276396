// heed-bench: timing and memory benchmarks, printed beside the papers' figures.
#include "app/common/command_registry.h"

int main(int argc, char** argv) {
  return heed::app::dispatchCommand("heed-bench", "heed's timing and memory benchmarks", argc,
                                    argv);
}
