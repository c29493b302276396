// SessionRecorder → MCAP → RecordingReader / SensorFrameReplay: what was recorded comes back,
// Foxglove mirror channels are present, a killed recorder leaves a readable file. Also writes
// the session used by the official TypeScript reader check (net.mcap_js).
#include <QtTest>

#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <fstream>

#include <chrono>
#include <thread>
#include <vector>

#include "net/codec/telemetry_codec.h"
#include "net/net_fixtures.h"
#include "net/protocol.h"
#include "net/record/recording_reader.h"
#include "net/record/session_recorder.h"

using namespace heed;

namespace {
constexpr int kFrames = 30, kLogs = 5;

void writeExpected(const std::string& path,
                   const std::map<std::string, std::pair<std::string, int>>& c) {
  std::ofstream f(path);
  f << "{\"channels\": {";
  bool first = true;
  for (const auto& [topic, v] : c) {
    f << (first ? "" : ", ") << "\"" << topic << "\": {\"schema\": \"" << v.first
      << "\", \"count\": " << v.second << "}";
    first = false;
  }
  f << "}}\n";
}
}  // namespace

class TestRecorder : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string session_;

 private slots:
  void initTestCase() {
    // The session lives in the build tree so that the TypeScript check can read it after us.
    const std::string out = std::string(HEED_BINARY_DIR) + "/tests/net_mcap_js";
    QVERIFY(QDir().mkpath(QString::fromStdString(out)));
    session_ = out + "/session.mcap";
    net::SessionRecorderOptions o;
    o.queue_capacity = 4 * kFrames;
    net::SessionRecorder rec(o);
    auto st = rec.open(session_);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    for (int i = 0; i < kFrames; ++i) {
      const double t = 100.0 + i / 30.0;
      QVERIFY(rec.writeSensorFrame(test::stereoFrame(t, i)));
      QVERIFY(rec.writePerception(test::perceptionResult(i, t)));
      net::RobotState rs;
      rs.stamp = t;
      rs.pose = {0.01 * i, 0, 0};
      QVERIFY(rec.writeRobotState(rs));
    }
    for (int i = 0; i < kLogs; ++i)
      QVERIFY(rec.writeLog(100.0 + i * 0.1, net::LogLevel::Info, "log line " + std::to_string(i)));
    QVERIFY(rec.writeEvent({100.5, "tracker", "PersonDetected", "person 10 detected", 10, {}}));
    QVERIFY(rec.writeMetadata("heed.run", {{"scenario", "interest"}, {"seed", "7"}}));
    QVERIFY2(rec.close().ok(), rec.stats().last_error.c_str());
    const auto s = rec.stats();
    QCOMPARE(s.dropped, std::uint64_t(0));
    QCOMPARE(s.written, s.queued);
    writeExpected(out + "/session.expected.json",
                  {{"heed/sensor_frame", {"heed.v1.SensorFrame", kFrames}},
                   {"heed/image", {"heed.v1.CameraImage", kFrames}},
                   {"heed/perception", {"heed.v1.Perception", kFrames}},
                   {"heed/maps", {"heed.v1.PlanViewMaps", kFrames}},
                   {"heed/faces", {"heed.v1.FaceCrops", kFrames}},
                   {"heed/robot_state", {"heed.v1.RobotState", kFrames}},
                   {"heed/log", {"heed.v1.Log", kLogs}},
                   {"heed/event", {"heed.v1.Event", 1}},
                   {"/foxglove/image", {"foxglove.CompressedImage", kFrames}},
                   {"/foxglove/maps", {"foxglove.Grid", kFrames}},
                   {"/foxglove/tracks", {"foxglove.SceneUpdate", kFrames}},
                   {"/foxglove/log", {"foxglove.Log", kLogs}},
                   {"/tf", {"foxglove.FrameTransform", 2 * kFrames}}});
  }

  void recording_listsEveryChannel_withCounts() {
    auto r = net::RecordingReader::open(session_);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QVERIFY((*r)->warnings().empty());
    QCOMPARE((*r)->channels().size(), std::size_t(13));
    QCOMPARE((*r)->count(net::topics::kSensorFrame), std::uint64_t(kFrames));
    QCOMPARE((*r)->count("/foxglove/maps"), std::uint64_t(kFrames));
    QCOMPARE((*r)->count("/tf"), std::uint64_t(2 * kFrames));
    QCOMPARE((*r)->startTime(), 100.0);
    QVERIFY(std::abs((*r)->endTime() - (100.0 + (kFrames - 1) / 30.0)) < 1e-6);
    QCOMPARE((*r)->metadata("heed.run").at("scenario"), std::string("interest"));
    QVERIFY((*r)->metadata("absent").empty());
    bool foxglove_schema = false;
    for (const auto& c : (*r)->channels()) foxglove_schema |= c.schema == "foxglove.SceneUpdate";
    QVERIFY(foxglove_schema);
  }

  void recordedPerception_comesBackWithMaps() {
    auto r = net::RecordingReader::open(session_);
    QVERIFY(r.ok());
    auto p = (*r)->readPerception(true);
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    QCOMPARE(p->size(), std::size_t(kFrames));
    const auto want = test::perceptionResult(7, 100.0 + 7 / 30.0);
    const auto& got = (*p)[7];
    QCOMPARE(got.frame, 7L);
    QCOMPARE(got.tracks.size(), want.tracks.size());
    QVERIFY(got.tracks[0].x == want.tracks[0].x);
    QCOMPARE(got.maps.likelihood.size(), want.maps.likelihood.size());
    QVERIFY(cv::norm(got.maps.likelihood, want.maps.likelihood, cv::NORM_INF) < 1e-3);
    QCOMPARE((*r)->readLogs().size(), std::size_t(kLogs));
  }

  void rawPayloads_recordedAsReceived_withTheirSchemas() {
    // A console records the telemetry bytes it received: they come back byte for byte under
    // their topics, each channel with its heed schema, decodable by the reader.
    const std::string path = dir_.filePath("console.mcap").toStdString();
    net::SessionRecorder rec;
    QVERIFY(rec.open(path).ok());
    std::vector<std::string> sent;
    for (int i = 0; i < 10; ++i) {
      sent.push_back(net::encodePerception(test::perceptionResult(i, 50.0 + i * 0.1)));
      QVERIFY(rec.writeRaw(net::topics::kPerception, 50.0 + i * 0.1, sent.back()));
    }
    QVERIFY(rec.writeRaw(net::topics::kEvent, 50.2,
                         net::encodeEvent({50.2, "tracker", "PersonDetected", "found", 3, {}})));
    QVERIFY(!rec.writeRaw("heed/unknown", 50.3, "x"));  // no schema to embed: refused
    QVERIFY(rec.close().ok());
    auto r = net::RecordingReader::open(path);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QCOMPARE((*r)->channels().size(), std::size_t(2));
    for (const auto& c : (*r)->channels()) {
      QCOMPARE(c.schema, std::string(c.topic == net::topics::kEvent ? "heed.v1.Event"
                                                                    : "heed.v1.Perception"));
    }
    auto& mcap = (*r)->mcap();
    mcap.select({0, ~0ull, {net::topics::kPerception}});
    for (const std::string& want : sent) {
      const auto m = mcap.next();
      QVERIFY(m);
      QCOMPARE(std::string(m->data), want);
    }
    QVERIFY(!mcap.next());
    auto p = (*r)->readPerception();
    QVERIFY(p.ok());
    QCOMPARE(p->size(), sent.size());
    QCOMPARE(p->back().frame, 9L);
  }

  void stepReplay_givesTheRecordedFramesExactly() {
    net::SensorFrameReplayOptions o;
    o.stepped = true;
    auto rp = net::SensorFrameReplay::open(session_, o);
    QVERIFY2(rp.ok(), rp.ok() ? "" : rp.message().c_str());
    QCOMPARE((*rp)->frameCount(), std::size_t(kFrames));
    int i = 0;
    while (auto f = (*rp)->next()) {
      const auto want = test::stereoFrame(100.0 + i / 30.0, i);
      QCOMPARE(f->stamp, want.stamp);
      QCOMPARE(cv::norm(f->left, want.left, cv::NORM_INF), 0.0);
      QCOMPARE(f->odom_pose.x, want.odom_pose.x);
      ++i;
    }
    QCOMPARE(i, kFrames);
    (*rp)->seek(20 / 30.0 - 1e-6);
    auto f = (*rp)->next();
    QVERIFY(f);
    QCOMPARE(f->stamp, 100.0 + 20 / 30.0);
  }

  void loopedReplay_keepsTimeMovingForward() {
    net::SensorFrameReplayOptions o;
    o.speed = 0;
    o.loop = true;
    auto rp = net::SensorFrameReplay::open(session_, o);
    QVERIFY(rp.ok());
    double last = -1;
    for (int i = 0; i < 2 * kFrames + 5; ++i) {
      auto f = (*rp)->next();
      QVERIFY(f);
      QVERIFY2(f->stamp > last,
               qPrintable(QString("frame %1: %2 after %3").arg(i).arg(f->stamp).arg(last)));
      last = f->stamp;
    }
  }

  void replayOptions_negativeSpeed_saysWhy() {
    net::SensorFrameReplayOptions o;
    o.speed = -1;
    auto rp = net::SensorFrameReplay::open(session_, o);
    QVERIFY(!rp.ok());
    QVERIFY(QString::fromStdString(rp.message()).contains("speed"));
  }

  void fullQueue_dropsAndCounts() {
    net::SessionRecorderOptions o;
    o.queue_capacity = 1;
    net::SessionRecorder rec(o);
    QVERIFY(rec.open((dir_.path() + "/drops.mcap").toStdString()).ok());
    int accepted = 0;
    for (int i = 0; i < 50; ++i) accepted += rec.writeSensorFrame(test::stereoFrame(i, i)) ? 1 : 0;
    QVERIFY(rec.close().ok());
    const auto s = rec.stats();
    QCOMPARE(s.queued, std::uint64_t(accepted));
    QCOMPARE(s.queued + s.dropped, std::uint64_t(50));
    QCOMPARE(s.written, s.queued);
    QVERIFY(!rec.writeSensorFrame(test::stereoFrame(0)));  // closed
  }

  // kill -9 loses at most the last second of what the recorder thread had written (its open
  // chunk, closed every chunk_max_duration = 1 s), plus what was still queued for it (at most
  // 256 values / 512 MB, counted here from its stats at the kill).
  void killedRecorder_leavesAFileReadableToTheLastSecond() {
    const std::string path = (dir_.path() + "/killed.mcap").toStdString();
    struct Report {
      double stamp;          // the frame just handed to the recorder
      double written_stamp;  // the last frame the recorder thread had written (-1: none)
      std::uint64_t queued;  // values still waiting for the recorder thread
    };
    int fds[2];
    QVERIFY(::pipe(fds) == 0);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(fds[0]);
      // Chunks far larger than the run's frames: only the 1 s rule closes them. Stamps are
      // wall seconds since the start, so that rule's second is a second of stamps.
      net::SessionRecorderOptions ro;
      ro.mcap.chunk_size = 512u << 20;
      net::SessionRecorder rec(ro);
      if (!rec.open(path)) ::_exit(1);
      rec.writeMetadata("heed.run", {{"mode", "kill"}});
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<double> stamps;
      for (;;) {
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rec.writeSensorFrame(test::stereoFrame(t, 0));
        stamps.push_back(t);
        const auto st = rec.stats();  // written counts the metadata, the first value
        const double written = st.written >= 2 ? stamps[st.written - 2] : -1;
        const Report rep{t, written, st.queued - st.written};
        if (::write(fds[1], &rep, sizeof rep) != sizeof rep) ::_exit(2);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));  // a ~100 Hz producer
      }
    }
    ::close(fds[1]);
    Report last{0, -1, 0};
    // Let it record 4.4 s of frames, then kill -9 (mid-chunk for a 1 s rule or a longer one).
    while (last.stamp < 4.4) QVERIFY(::read(fds[0], &last, sizeof last) == sizeof last);
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    for (Report r; ::read(fds[0], &r, sizeof r) == sizeof r;) last = r;  // reports not yet read
    ::close(fds[0]);
    auto r = net::RecordingReader::open(path);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QVERIFY(!(*r)->mcap().hasSummary());
    QVERIFY(!(*r)->warnings().empty());
    QCOMPARE((*r)->metadata("heed.run").at("mode"), std::string("kill"));
    double last_read = -1;
    int n = 0;
    while (auto f = (*r)->nextSensorFrame()) {
      last_read = f->stamp;
      ++n;
    }
    QVERIFY(n > 0);
    QVERIFY(last.written_stamp > 0);
    qInfo(
        "sent up to %.2f s; the recorder had written up to %.2f s, %llu values still queued; "
        "recovered up to %.2f s: %.2f s of what was written lost",
        last.stamp, last.written_stamp, static_cast<unsigned long long>(last.queued), last_read,
        last.written_stamp - last_read);
    // One second of chunk, plus the frame being written when the chunk came due (up to ~0.2 s
    // under a sanitizer on a loaded machine).
    QVERIFY2(last.written_stamp - last_read <= 1.0 + 0.25,
             qPrintable(QString("written up to %1 s, recovered up to %2 s")
                            .arg(last.written_stamp)
                            .arg(last_read)));
  }
};

QTEST_APPLESS_MAIN(TestRecorder)
#include "tst_recorder.moc"
