#pragma once
// heed-robot's command line: where the robot's input comes from (simulator, replay, a UVC
// stereo camera, a folder of RGB-D frames), how it listens (endpoints, CURVE keys), what it
// records and which skill it starts with. Every option may also come from a --config file.
#include <map>
#include <string>

#include <CLI/CLI.hpp>

namespace heed::app::robot {

struct RobotCommandLine {
  std::string sim;  // scenario file or shipped name
  bool fast = false;
  double duration = 0;  // s
  unsigned long long seed = 0;
  std::map<std::string, std::string> set;  // scenario parameters
  std::string replay;                      // .mcap
  std::string stereo_camera;   // UVC device (index, /dev/videoN) or side-by-side video file
  std::string calib;           // its calibration file
  std::string rgbd_folder;     // folder of colour + depth PNG pairs
  std::string camera;          // its camera file (default: meta.yaml in the folder)
  double camera_rate = 15;     // Hz, real cameras
  double camera_height = 1.0;  // m, PTU centre above the floor (real cameras)
  double ptu_tilt_deg = 0;     // the fixed PTU's tilt (real cameras)
  bool loop = false;
  double rate = 1.0;  // replay speed
  std::string telemetry = "tcp://127.0.0.1:7701";
  std::string commands = "tcp://127.0.0.1:7702";
  std::string keys;                     // server key pair file
  std::string authorized_keys;          // client public keys
  std::string record;                   // .mcap
  std::string skill;                    // started at launch
  std::string interest;                 // interest rule base (FLL)
  std::string align;                    // Align Robot To PTU rule base (FLL)
  std::string detector = "likelihood";  // candidate source: likelihood | background
  double people_enter_after = -1;       // s, simulator; < 0: auto (see the option)
  double control_rate = 15;
  double watchdog = 0.5;
  double maps_rate = 5, image_rate = 10;
  std::string keygen_out;  // keygen sub-command
};

// Defines every option on `app` (and the keygen sub-command), writing into `cl`.
void defineOptions(CLI::App& app, RobotCommandLine& cl);

}  // namespace heed::app::robot
