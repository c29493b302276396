#include "app/robot/robot_launch.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <numbers>

#include <opencv2/core/utils/logger.hpp>

#include "app/common/resource_dir.h"
#include "app/robot/robot_options.h"
#include "core/candidates/background_options.h"
#include "core/interest/interest_estimator.h"
#include "net/transport/security.h"
#include "robot/devices/camera_devices.h"
#include "robot/devices/replay_devices.h"
#include "robot/server/robot_runtime.h"
#include "robot/server/robot_server.h"
#include "robot/sim/scenario.h"
#include "robot/skills/skill.h"

namespace heed::app::robot {

namespace {

namespace hr = heed::robot;

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

int keygen(const std::string& out) {
  auto pair = net::generateCurveKeyPair();
  if (!pair) {
    std::cerr << "heed-robot keygen: " << pair.message() << "\n";
    return 1;
  }
  if (auto st = net::saveKeyPair(out, *pair); !st) {
    std::cerr << "heed-robot keygen: " << st.message() << "\n";
    return 1;
  }
  std::cout << "wrote the secret key pair to " << out << " (mode 0600) and the public key to "
            << out << ".pub\n"
            << "start the robot with --keys " << out
            << " and give consoles the .pub file; put each console's public key in the file "
               "passed as --authorized-keys\n";
  return 0;
}

core::Result<net::ServerSecurity> security(const RobotCommandLine& cl) {
  net::ServerSecurity s;
  if (cl.keys.empty()) {
    s.curve = false;
    s.allow_plaintext_on_loopback = true;
    for (const std::string& ep : {cl.telemetry, cl.commands})
      if (!net::isLoopbackEndpoint(ep))
        return core::makeError(
            "refusing to listen on " + ep + " without encryption: only loopback endpoints may be " +
            "plaintext. Make keys with `heed-robot keygen --out robot.key`, start with --keys " +
            "robot.key, and list the consoles' public keys in a file given as --authorized-keys");
    return s;
  }
  auto pair = net::loadKeyPair(cl.keys);
  if (!pair) return core::makeError("--keys " + cl.keys + ": " + pair.message());
  s.server = *pair;
  s.authorized_keys_file = cl.authorized_keys;
  if (cl.authorized_keys.empty())
    return core::makeError(
        "--keys needs --authorized-keys FILE: the consoles' public keys "
        "(one per line) that may connect");
  return s;
}

core::Result<hr::RobotDevices> devices(const RobotCommandLine& cl, const std::string& res) {
  if (!cl.sim.empty()) {
    auto file = hr::resolveScenario(cl.sim, res);
    if (!file) return file.error();
    hr::sim::PeopleDelay delay{std::max(0.0, cl.people_enter_after), 0.0};
    if (cl.people_enter_after < 0 && cl.detector == "background") {
      // auto: the background source's registration sees the empty room. Twice its frames and
      // a second: perception may run behind the camera.
      delay = {1.0, 2.0 * core::BackgroundOptions{}.registration_frames};
    }
    return hr::simDevices(*file, cl.set, cl.seed, delay);
  }
  if (!cl.replay.empty()) {
    hr::ReplayDeviceOptions o;
    o.speed = cl.rate;
    o.loop = cl.loop;
    o.resources_dir = res;
    return hr::replayDevices(cl.replay, o);
  }
  hr::CameraDeviceOptions co;
  co.mount.height = cl.camera_height;
  co.ptu.tilt = cl.ptu_tilt_deg * std::numbers::pi / 180.0;
  co.rate = cl.camera_rate;
  co.loop = cl.loop;
  if (!cl.stereo_camera.empty()) return hr::uvcStereoDevices(cl.stereo_camera, cl.calib, co);
  if (!cl.rgbd_folder.empty()) return hr::rgbdFolderDevices(cl.rgbd_folder, cl.camera, co);
  return core::makeError(
      "nothing to run on: give --sim SCENARIO, --replay FILE.mcap, --stereo-camera "
      "DEVICE --calib FILE or --rgbd-folder DIR (see --help)");
}

core::Result<hr::RobotServerOptions> serverOptions(const RobotCommandLine& cl,
                                                   const std::string& res) {
  hr::RobotServerOptions o;
  auto sec = security(cl);
  if (!sec) return sec.error();
  o.security = *sec;
  o.telemetry_endpoint = cl.telemetry;
  o.command_endpoint = cl.commands;
  o.perception.interest_file = app::interestFile(cl.interest, res);
  core::parseCandidateSource(cl.detector, o.perception.detector);  // checked by the option
  o.align_fll = cl.align.empty() ? res + "/fuzzy/align_robot_to_ptu.fll" : cl.align;
  o.control_rate = cl.control_rate;
  o.watchdog_timeout = cl.watchdog;
  o.rates.maps = cl.maps_rate;
  o.rates.image = cl.image_rate;
  o.record_path = cl.record;
  return o;
}

void printBanner(hr::RobotServer& s, const RobotCommandLine& cl) {
  std::cout << "heed-robot: " << s.devices().description << "\n"
            << "  telemetry " << s.telemetryEndpoint() << "\n"
            << "  commands  " << s.commandEndpoint() << "\n"
            << "  camera "
            << (s.devices().read_only
                    ? std::string("as recorded")
                    : std::to_string(static_cast<int>(s.devices().camera_rate)) + " Hz")
            << ", control " << cl.control_rate << " Hz, maps " << cl.maps_rate << " Hz, image "
            << cl.image_rate << " Hz, watchdog " << cl.watchdog << " s\n"
            << "  security " << (cl.keys.empty() ? "plaintext (loopback only)" : "CURVE") << "\n";
  if (!cl.record.empty()) std::cout << "  recording to " << cl.record << "\n";
  for (const auto& d : s.degraded()) std::cout << "  degraded: " << d << "\n";
  std::cout << std::flush;
}

}  // namespace

int launch(int argc, char** argv) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  CLI::App app{"heed-robot"};
  RobotCommandLine cl;
  defineOptions(app, cl);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!cl.keygen_out.empty()) return keygen(cl.keygen_out);
  const std::string res = resourcesDir();
  auto dev = devices(cl, res);
  if (!dev) {
    std::cerr << "heed-robot: " << dev.message() << "\n";
    return 2;
  }
  auto opts = serverOptions(cl, res);
  if (!opts) {
    std::cerr << "heed-robot: " << opts.message() << "\n";
    return 2;
  }
  const bool sim = dev->world != nullptr;
  auto server = hr::RobotServer::create(std::move(*dev), std::move(*opts));
  if (!server) {
    std::cerr << "heed-robot: " << server.message() << "\n";
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  printBanner(**server, cl);
  (*server)->onEvent([](const net::EventMessage& e) {
    std::printf("%9.2f s  %-16s %-22s %s\n", e.stamp, e.source.c_str(), e.type.c_str(),
                e.text.c_str());
    std::fflush(stdout);
  });
  if (!cl.skill.empty()) {
    net::Reply r = (*server)->handle({0, "heed-robot", net::StartSkill{cl.skill, {}}});
    if (!r.ok()) {
      std::cerr << "heed-robot: --skill " << cl.skill << ": " << r.message << "\n";
      return 2;
    }
  }
  hr::RunLoopOptions lo;
  lo.fast = cl.fast;
  lo.duration = cl.duration;
  lo.stop = &g_stop;
  auto done = sim ? hr::runSimulation(**server, lo) : hr::runThreaded(**server, lo);
  if (!done) {
    std::cerr << "heed-robot: " << done.message() << "\n";
    return 1;
  }
  if (auto st = (*server)->streams().stopRecording(); !st)
    std::cerr << "heed-robot: the recording did not close cleanly: " << st.message() << "\n";
  std::cout << "heed-robot: stopped after " << done->device_seconds << " s (" << done->wall_seconds
            << " s wall)" << (g_stop ? ", on a signal" : "") << "\n";
  return 0;
}

}  // namespace heed::app::robot
