#include "app/robot/robot_options.h"

namespace heed::app::robot {

void defineOptions(CLI::App& app, RobotCommandLine& cl) {
  app.description(
      "heed-robot: the robot side of heed — perception, agents, skills — serving operator "
      "consoles over ZeroMQ. Run it on the simulator (--sim) or on a recording (--replay).");
  auto* sim = app.add_option("--sim", cl.sim, "scenario file, or the name of a shipped scenario (interest, crowd, …)");
  auto* replay = app.add_option("--replay", cl.replay, "replay a recording's sensor frames (.mcap)")
                     ->check(CLI::ExistingFile);
  sim->excludes(replay);
  app.add_flag("--fast", cl.fast, "simulator: run as fast as possible instead of in real time")
      ->needs(sim);
  app.add_option("--duration", cl.duration, "stop after this many seconds (0 = run until stopped)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--seed", cl.seed, "simulator: random seed (0 = the scenario's own)")->needs(sim);
  app.add_option("--set", cl.set, "simulator: scenario parameter NAME=VALUE (repeatable)")
      ->needs(sim)
      ->delimiter(',');
  app.add_flag("--loop", cl.loop, "replay: start again at the end")->needs(replay);
  app.add_option("--rate", cl.rate, "replay: speed (1 = as recorded, 0 = as fast as possible)")
      ->check(CLI::Range(0.0, 100.0))
      ->needs(replay);
  app.add_option("--telemetry", cl.telemetry, "telemetry endpoint (PUB)")->capture_default_str();
  app.add_option("--commands", cl.commands, "command endpoint (ROUTER)")->capture_default_str();
  app.add_option("--keys", cl.keys, "the robot's CURVE key pair (from `heed-robot keygen`)")
      ->check(CLI::ExistingFile);
  app.add_option("--authorized-keys", cl.authorized_keys,
                 "file of console public keys allowed to connect (one per line)")
      ->check(CLI::ExistingFile);
  app.add_option("--record", cl.record, "record the session to this .mcap file");
  app.add_option("--skill", cl.skill, "start this skill at launch (LookForPerson, FacePerson, FollowPerson, Interact)");
  app.add_option("--interest", cl.interest, "interest rule base (FLL); default: the shipped one")
      ->check(CLI::ExistingFile);
  app.add_option("--align", cl.align, "Align Robot To PTU rule base (FLL); default: the shipped one")
      ->check(CLI::ExistingFile);
  app.add_option("--control-rate", cl.control_rate, "behaviours and skills (Hz)")->capture_default_str()
      ->check(CLI::Range(1.0, 200.0));
  app.add_option("--watchdog", cl.watchdog, "stop the platform when perception or control is silent this long (s)")->capture_default_str()
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--maps-rate", cl.maps_rate, "plan-view maps on the wire (Hz)")->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--image-rate", cl.image_rate, "camera image on the wire (Hz)")->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  auto* keygen = app.add_subcommand("keygen", "write a new CURVE key pair (FILE and FILE.pub)");
  keygen->add_option("--out", cl.keygen_out, "the secret key file to write")->required();
  app.require_subcommand(0, 1);
}

}  // namespace heed::app::robot
