// heed-robot: the headless robot server. Parses the command line and hands over to
// robot_launch.cpp.
#include "app/robot/robot_launch.h"

int main(int argc, char** argv) { return heed::app::robot::launch(argc, argv); }
