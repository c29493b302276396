// heed-eval: runs perception on frames, scenarios and recordings and scores it.
#include "app/common/command_registry.h"

int main(int argc, char** argv) {
  return heed::app::dispatchCommand("heed-eval", "heed's evaluations against the papers", argc,
                                    argv);
}
