#pragma once
// heed-robot from its command line to exit: devices, server, run loop, signals, exit code.
namespace heed::app::robot {
int launch(int argc, char** argv);
}
