// heed-fuzzy: evaluate, explain, check and time an FLL rule base with heed's engine.
#include "app/common/command_registry.h"

int main(int argc, char** argv) {
  return heed::app::dispatchCommand("heed-fuzzy", "heed's fuzzy engine on FLL rule bases", argc,
                                    argv);
}
