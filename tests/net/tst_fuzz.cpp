// Fuzzer-style robustness: random and mutated bytes into every decoder and the MCAP reader
// for a bounded number of rounds. Passing = no crash, no hang, errors as Results (run under
// ASan with -DCMAKE_CXX_FLAGS=-fsanitize=address to check for leaks too).
#include <QtTest>

#include <chrono>
#include <fstream>
#include <functional>
#include <random>

#include <google/protobuf/stubs/logging.h>

#include "net/codec/command_codec.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/mcap/mcap_reader.h"
#include "net/net_fixtures.h"
#include "net/record/recording_reader.h"
#include "net/record/session_recorder.h"

using namespace heed;

namespace {
constexpr int kRounds = 1500;      // per decoder
constexpr double kMaxSeconds = 8;  // per decoder, whichever comes first

std::string mutate(std::string s, std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 5), byte(0, 255);
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (kind(rng)) {
      case 0:
        s[at] = static_cast<char>(byte(rng));
        break;  // replace
      case 1:
        s[at] ^= static_cast<char>(1 << (rng() % 8));
        break;  // bit flip
      case 2:
        s.erase(at, 1 + rng() % 16);
        break;  // delete
      case 3:
        s.insert(at, std::string(1 + rng() % 16, char(byte(rng))));
        break;  // insert
      case 4:
        s.resize(at);
        break;  // truncate
      case 5:
        s[at] = static_cast<char>(0xff);
        if (at + 1 < s.size()) s[at + 1] = '\x7f';
        break;
    }
  }
  return s;
}

std::string randomBytes(std::mt19937& rng) {
  std::string s(rng() % 512, '\0');
  for (auto& c : s) c = static_cast<char>(rng());
  return s;
}

struct Corpus {
  const char* name;
  std::string seed;
  std::function<bool(const std::string&)> decode;  // true = decoded
};
}  // namespace

class TestFuzz : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    google::protobuf::SetLogHandler(nullptr);  // invalid UTF-8 etc. are expected here
  }

  void decoders_survive_randomAndMutatedBytes() {
    const auto frame = test::stereoFrame(1.0);
    const auto rgbd = test::rgbdFrame(1.0, true);
    const auto result = test::perceptionResult(1, 1.0);
    net::SensorFrameCodecOptions jpeg;
    jpeg.images = net::ImageCodec::Jpeg;
    std::vector<Corpus> corpora = {
        {"SensorFrame png", *net::encodeSensorFrame(frame),
         [](const std::string& b) { return net::decodeSensorFrame(b).ok(); }},
        {"SensorFrame jpeg", *net::encodeSensorFrame(frame, jpeg),
         [](const std::string& b) { return net::decodeSensorFrame(b).ok(); }},
        {"SensorFrame rgbd raw", *net::encodeSensorFrame(rgbd),
         [](const std::string& b) { return net::decodeSensorFrame(b).ok(); }},
        {"CameraImage", *net::encodeCameraImage(frame.left, 1, 1),
         [](const std::string& b) { return net::decodeCameraImage(b).ok(); }},
        {"Perception", net::encodePerception(result),
         [](const std::string& b) { return net::decodePerception(b).ok(); }},
        {"PlanViewMaps", net::encodePlanViewMaps(result.maps, 1, 1),
         [](const std::string& b) { return net::decodePlanViewMaps(b).ok(); }},
        {"FaceCrops", net::encodeFaceCrops(result.faces, 1, 1),
         [](const std::string& b) { return net::decodeFaceCrops(b).ok(); }},
        {"RobotState", net::encodeRobotState({}),
         [](const std::string& b) { return net::decodeRobotState(b).ok(); }},
        {"Event", net::encodeEvent({1, "a", "b", "c", 1, {{"k", "v"}}}),
         [](const std::string& b) { return net::decodeEvent(b).ok(); }},
        {"Log", net::encodeLog({1, net::LogLevel::Info, "m", "n", "f", 1}),
         [](const std::string& b) { return net::decodeLog(b).ok(); }},
        {"Heartbeat", net::encodeHeartbeat({"r", 1, 2, 3}, 1),
         [](const std::string& b) { return net::decodeHeartbeat(b).ok(); }},
        {"Stats", net::encodeStats({1, {{"t", 1, 2, 3, 4, 5, 6, 7}}, 1, 2, 3, 4, 5}),
         [](const std::string& b) { return net::decodeStats(b).ok(); }},
        {"CommandNotice", net::encodeCommandNotice({1, "c", 2, "Ping", 0, ""}),
         [](const std::string& b) { return net::decodeCommandNotice(b).ok(); }},
        {"Command", net::encodeCommand({3, "c", net::SetTerm{"s", "v", "t", {1, 2, 3}}}),
         [](const std::string& b) { return net::decodeCommand(b).ok(); }},
        {"Reply",
         [] {
           net::Reply r = net::Reply::success(1);
           r.config = net::Config{{{"a", "b"}}, {{"k", "v"}}, {}};
           return net::encodeReply(r);
         }(),
         [](const std::string& b) { return net::decodeReply(b).ok(); }},
        {"Header", net::encodeLog({}),
         [](const std::string& b) { return net::peekHeader(b).ok(); }},
    };
    std::mt19937 rng(20261213);
    for (const auto& c : corpora) {
      QVERIFY2(c.decode(c.seed), c.name);  // the unmutated seed decodes
      int decoded = 0, rounds = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (; rounds < kRounds; ++rounds) {
        const std::string input = rounds % 4 == 0 ? randomBytes(rng) : mutate(c.seed, rng);
        decoded += c.decode(input) ? 1 : 0;
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
            kMaxSeconds)
          break;
      }
      qInfo("%-20s %5d rounds, %5d still decoded", c.name, rounds, decoded);
    }
  }

  void mcapReader_survives_mutatedFiles() {
    const std::string good = (dir_.path() + "/good.mcap").toStdString();
    {
      net::SessionRecorderOptions o;
      o.mcap.chunk_size = 8 * 1024;  // many chunks and indexes to damage
      o.camera_image = false;
      net::SessionRecorder rec(o);
      QVERIFY(rec.open(good).ok());
      for (int i = 0; i < 10; ++i) {
        QVERIFY(rec.writePerception(test::perceptionResult(i, i * 0.1, 2)));
        QVERIFY(rec.writeLog(i * 0.1, net::LogLevel::Info, "tick"));
      }
      QVERIFY(rec.close().ok());
    }
    std::ifstream f(good, std::ios::binary);
    const std::string seed{std::istreambuf_iterator<char>(f), {}};
    std::mt19937 rng(7);
    const std::string path = (dir_.path() + "/fuzz.mcap").toStdString();
    int opened = 0, messages = 0, rounds = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (; rounds < 400; ++rounds) {
      std::string d = mutate(seed, rng);
      if (rounds % 5 == 0) d = seed.substr(0, rng() % seed.size());
      std::ofstream(path, std::ios::binary | std::ios::trunc)
          .write(d.data(), static_cast<std::streamsize>(d.size()));
      auto r = net::RecordingReader::open(path);
      if (!r) continue;
      ++opened;
      (*r)->mcap().seek((*r)->mcap().startTime() + 100'000'000);
      (*r)->mcap().select({});
      while (auto m = (*r)->mcap().next()) ++messages;
      auto p = (*r)->readPerception(true);
      (void)p;
      (void)(*r)->readLogs();
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 20) break;
    }
    qInfo("MCAP: %d damaged files, %d opened, %d messages read", rounds, opened, messages);
    QVERIFY(opened > 0);
  }
};

QTEST_APPLESS_MAIN(TestFuzz)
#include "tst_fuzz.moc"
