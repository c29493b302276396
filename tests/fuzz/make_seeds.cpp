// Writes the seeds of the harnesses whose inputs the repository holds no file of: recordings
// (mcap/) and the codecs' messages (<codec>_codec/, each with the harness's selector byte
// first), all made by heed's own writer and encoders from the net tests' values.
// Usage: fuzz_make_seeds OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "net/codec/command_codec.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/net_fixtures.h"
#include "net/record/session_recorder.h"

namespace {

namespace fs = std::filesystem;
using namespace heed;

void put(const fs::path& dir, const std::string& name, char selector, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << selector << bytes;
}

bool recording(const fs::path& dir, const std::string& name, int zstd_level, int frames) {
  fs::create_directories(dir);
  net::SessionRecorderOptions o;
  o.mcap.chunk_size = 4 * 1024;  // several chunks and message indexes
  o.mcap.zstd_level = zstd_level;
  o.camera_image = false;
  o.record_sensor_frames = false;
  net::SessionRecorder rec(o);
  if (!rec.open((dir / name).string())) return false;
  rec.writeMetadata("heed.run", {{"scenario", "interest"}});
  for (int i = 0; i < frames; ++i) {
    rec.writePerception(test::perceptionResult(i, i * 0.1, 2));
    rec.writeLog(i * 0.1, net::LogLevel::Info, "tick");
  }
  return rec.close().ok();
}

void codecs(const fs::path& out) {
  const auto frame = test::stereoFrame(1.0);
  const auto rgbd = test::rgbdFrame(1.0, true);
  const auto result = test::perceptionResult(1, 1.0);
  net::SensorFrameCodecOptions raw;
  raw.images = net::ImageCodec::RawZstd;
  put(out / "sensor_codec", "stereo_png", 0, *net::encodeSensorFrame(frame));
  put(out / "sensor_codec", "rgbd_raw", 0, *net::encodeSensorFrame(rgbd, raw));
  put(out / "sensor_codec", "camera_image", 1, *net::encodeCameraImage(frame.left, 1, 1));
  put(out / "perception_codec", "perception", 0, net::encodePerception(result));
  put(out / "perception_codec", "maps", 1, net::encodePlanViewMaps(result.maps, 1, 1));
  put(out / "perception_codec", "faces", 2, net::encodeFaceCrops(result.faces, 1, 1));
  put(out / "telemetry_codec", "header", 0, net::encodeLog({}));
  put(out / "telemetry_codec", "state", 1, net::encodeRobotState({}));
  put(out / "telemetry_codec", "event", 2, net::encodeEvent({1, "a", "b", "c", 1, {{"k", "v"}}}));
  put(out / "telemetry_codec", "log", 3,
      net::encodeLog({1, net::LogLevel::Info, "m", "n", "f", 1}));
  put(out / "telemetry_codec", "heartbeat", 4, net::encodeHeartbeat({"r", 1, 2, 3}, 1));
  put(out / "telemetry_codec", "stats", 5,
      net::encodeStats({1, {{"t", 1, 2, 3, 4, 5, 6, 7}}, 1, 2, 3, 4, 5}));
  put(out / "telemetry_codec", "notice", 6, net::encodeCommandNotice({1, "c", 2, "Ping", 0, ""}));
  put(out / "command_codec", "set_term", 0,
      net::encodeCommand({3, "c", net::SetTerm{"s", "v", "t", {1, 2, 3}}}));
  net::Reply reply = net::Reply::success(1);
  net::Config config;
  config.systems = {{"a", "b"}};
  config.parameters = {{"k", "v"}};
  config.camera = {500, 500, 160, 120, 320, 240};
  config.robot = "sim";
  reply.config = config;
  put(out / "command_codec", "reply", 1, net::encodeReply(reply));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path out(argv[1]);
  codecs(out);
  if (!recording(out / "mcap", "zstd.mcap", 1, 12) || !recording(out / "mcap", "plain.mcap", 0, 6))
    return 1;
  // A recording cut off while it was written: no summary, read by scanning.
  std::ifstream in(out / "mcap" / "zstd.mcap", std::ios::binary);
  const std::string whole{std::istreambuf_iterator<char>(in), {}};
  std::ofstream(out / "mcap" / "cut.mcap", std::ios::binary)
      << whole.substr(0, whole.size() * 2 / 3);
  return 0;
}
