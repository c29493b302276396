// heed-console: the operator console. See console_launch.cpp.
#include "app/console/console_launch.h"

int main(int argc, char** argv) { return heed::app::console::launch(argc, argv); }
