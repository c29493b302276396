#include "app/robot/robot_options.h"

#include "app/common/cli.h"

namespace heed::app::robot {

namespace {
// Where the frames come from: simulator, replay, stereo camera, RGB-D folder. Returns --sim.
CLI::Option* defineSources(CLI::App& app, RobotCommandLine& cl) {
  auto* sim = app.add_option(
      "--sim", cl.sim, "scenario file, or the name of a shipped scenario (interest, crowd, …)");
  auto* replay = app.add_option("--replay", cl.replay, "replay a recording's sensor frames (.mcap)")
                     ->check(CLI::ExistingFile);
  auto* stereo =
      app.add_option("--stereo-camera", cl.stereo_camera,
                     "a UVC stereo camera with side-by-side frames: its index, /dev/videoN, or a "
                     "video file of such frames");
  auto* calib =
      app.add_option("--calib", cl.calib,
                     "the stereo camera's calibration: cv::stereoCalibrate's K1 D1 K2 D2 R T "
                     "image_width image_height (.yml/.xml), or a Middlebury calib.txt")
          ->check(CLI::ExistingFile);
  stereo->needs(calib);
  calib->needs(stereo);
  auto* rgbd =
      app.add_option("--rgbd-folder", cl.rgbd_folder,
                     "a folder of colour + depth PNG pairs (<name>color.png + <name>depth.png, or "
                     "color/ + depth/)")
          ->check(CLI::ExistingDirectory);
  app.add_option("--camera", cl.camera,
                 "the RGB-D folder's camera file (default: meta.yaml in the folder)")
      ->check(CLI::ExistingFile)
      ->needs(rgbd);
  for (CLI::Option* a : {sim, replay, stereo, rgbd})
    for (CLI::Option* b : {sim, replay, stereo, rgbd})
      if (a != b) a->excludes(b);
  app.add_option("--camera-rate", cl.camera_rate, "real cameras: frames taken per second (Hz)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 200.0));
  app.add_option("--camera-height", cl.camera_height,
                 "real cameras: the PTU centre's height above the floor (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 5.0));
  app.add_option("--ptu-tilt", cl.ptu_tilt_deg,
                 "real cameras: the fixed PTU's tilt (degrees, up is positive)")
      ->capture_default_str()
      ->check(CLI::Range(-90.0, 90.0));
  app.add_flag("--fast", cl.fast, "simulator: run as fast as possible instead of in real time")
      ->needs(sim);
  app.add_option("--duration", cl.duration, "stop after this many seconds (0 = run until stopped)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--seed", cl.seed, "simulator: random seed (0 = the scenario's own)")->needs(sim);
  app.add_option("--set", cl.set, "simulator: scenario parameter NAME=VALUE (repeatable)")
      ->needs(sim)
      ->delimiter(',');
  app.add_flag("--loop", cl.loop, "replay, RGB-D folder: start again at the end");
  app.add_option("--rate", cl.rate, "replay: speed (1 = as recorded, 0 = as fast as possible)")
      ->check(CLI::Range(0.0, 100.0))
      ->needs(replay);
  return sim;
}

// How the robot serves consoles and what it runs: endpoints, keys, recording, skills, rule
// bases, the candidate source, rates.
void defineService(CLI::App& app, RobotCommandLine& cl, CLI::Option* sim) {
  app.add_option("--telemetry", cl.telemetry, "telemetry endpoint (PUB)")->capture_default_str();
  app.add_option("--commands", cl.commands, "command endpoint (ROUTER)")->capture_default_str();
  app.add_option("--keys", cl.keys, "the robot's CURVE key pair (from `heed-robot keygen`)")
      ->check(CLI::ExistingFile);
  app.add_option("--authorized-keys", cl.authorized_keys,
                 "file of console public keys allowed to connect (one per line)")
      ->check(CLI::ExistingFile);
  app.add_option("--record", cl.record, "record the session to this .mcap file");
  app.add_option("--skill", cl.skill,
                 "start this skill at launch (LookForPerson, FacePerson, FollowPerson, Interact)");
  addInterestOption(app, cl.interest);
  app.add_option("--detector", cl.detector,
                 "where person candidates come from: 'likelihood' (the likelihood map) or "
                 "'background' (objects above a background height map registered over the first "
                 "frames, with no one in view; SetParameter perception.background.register=1 "
                 "registers again)")
      ->check(CLI::IsMember({"likelihood", "background"}))
      ->capture_default_str();
  app.add_option(
         "--people-enter-after", cl.people_enter_after,
         "simulator: every person enters this many seconds later than the scenario says "
         "(default: 0, or with --detector background twice the registration's 20 frames and "
         "a second, so that the robot registers the empty room as it would before people "
         "arrive)")
      ->check(CLI::Range(0.0, 3600.0))
      ->needs(sim)
      ->default_str("auto");
  app.add_option("--align", cl.align,
                 "Align Robot To PTU rule base (FLL); default: the shipped one")
      ->check(CLI::ExistingFile);
  app.add_option("--control-rate", cl.control_rate, "behaviours and skills (Hz)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 200.0));
  app.add_option("--watchdog", cl.watchdog,
                 "stop the platform when perception or control is silent this long (s)")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--maps-rate", cl.maps_rate, "plan-view maps on the wire (Hz)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--image-rate", cl.image_rate, "camera image on the wire (Hz)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
}
}  // namespace

void defineOptions(CLI::App& app, RobotCommandLine& cl) {
  app.description(
      "heed-robot: the robot side of heed — perception, agents, skills — serving operator "
      "consoles over ZeroMQ. Run it on the simulator (--sim), on a recording (--replay), on a "
      "UVC stereo camera (--stereo-camera --calib) or on a folder of RGB-D frames "
      "(--rgbd-folder).");
  app.set_config("--config", "",
                 "read options from this file (TOML or INI: one `name = value` per long option)");
  CLI::Option* sim = defineSources(app, cl);
  defineService(app, cl, sim);
  auto* keygen = app.add_subcommand("keygen", "write a new CURVE key pair (FILE and FILE.pub)");
  keygen->add_option("--out", cl.keygen_out, "the secret key file to write")->required();
  app.require_subcommand(0, 1);
}

}  // namespace heed::app::robot
