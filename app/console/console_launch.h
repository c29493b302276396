#pragma once
// heed-console from its command line to exit: connect to a robot (or start the demo robot),
// show the main window, optionally take a screenshot and quit.
namespace heed::app::console {
int launch(int argc, char** argv);
}
