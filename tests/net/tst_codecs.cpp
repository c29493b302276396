// Codecs core <-> heed.v1: every message survives a round trip with its values; bad bytes
// give an error that says what is wrong.
#include <QtTest>

#include "net/codec/command_codec.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/net_fixtures.h"
#include "net/protocol.h"

using namespace heed;

class TestCodecs : public QObject {
  Q_OBJECT
 private slots:
  void sensorFrame_stereoPng_roundTripsExactly() {
    const auto f = test::stereoFrame(12.5);
    auto bytes = net::encodeSensorFrame(f);
    QVERIFY2(bytes.ok(), bytes.ok() ? "" : bytes.message().c_str());
    auto d = net::decodeSensorFrame(*bytes);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->kind, core::FrameKind::Stereo);
    QCOMPARE(d->stamp, 12.5);
    QCOMPARE(cv::norm(d->left, f.left, cv::NORM_INF), 0.0);
    QCOMPARE(cv::norm(d->right, f.right, cv::NORM_INF), 0.0);
    QCOMPARE(d->stereo.left.fx, 200.5);
    QCOMPARE(d->stereo.left.height, 120);
    QCOMPARE(d->stereo.baseline, 0.12);
    QCOMPARE(d->stereo.doffs, 1.5);
    QCOMPARE(d->ptu.pan, 0.25);
    QCOMPARE(d->ptu.tilt, -0.125);
    QCOMPARE(d->odom_pose.y, -2.25);
    QCOMPARE(d->odom_pose.theta, 0.5);
  }

  void sensorFrame_rgbd_depthIsLossless_data() {
    QTest::addColumn<bool>("float_depth");
    QTest::addColumn<int>("codec");
    QTest::newRow("u16 png") << false << int(net::ImageCodec::Png);
    QTest::newRow("u16 jpeg request") << false << int(net::ImageCodec::Jpeg);
    QTest::newRow("f32 png request") << true << int(net::ImageCodec::Png);
    QTest::newRow("f32 raw") << true << int(net::ImageCodec::RawZstd);
  }
  void sensorFrame_rgbd_depthIsLossless() {
    QFETCH(bool, float_depth);
    QFETCH(int, codec);
    const auto f = test::rgbdFrame(3.0, float_depth);
    net::SensorFrameCodecOptions o;
    o.images = static_cast<net::ImageCodec>(codec);
    auto bytes = net::encodeSensorFrame(f, o);
    QVERIFY(bytes.ok());
    auto d = net::decodeSensorFrame(*bytes);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->kind, core::FrameKind::Rgbd);
    QCOMPARE(d->depth.type(), f.depth.type());
    QCOMPARE(cv::norm(d->depth, f.depth, cv::NORM_INF), 0.0);
    QCOMPARE(d->rgbd.intrinsics.fy, 101.0);
    if (o.images != net::ImageCodec::Jpeg) QCOMPARE(cv::norm(d->color, f.color, cv::NORM_INF), 0.0);
  }

  void sensorFrameOptions_badQuality_saysWhy() {
    net::SensorFrameCodecOptions o;
    o.jpeg_quality = 0;
    auto r = net::encodeSensorFrame(test::stereoFrame(0), o);
    QVERIFY(!r.ok());
    QVERIFY(QString::fromStdString(r.message()).contains("jpeg_quality"));
  }

  void cameraImage_roundTrip_keepsSizeAndStamp() {
    const auto f = test::stereoFrame(4.0);
    auto b = net::encodeCameraImage(f.left, 4.0, 17, 90);
    QVERIFY(b.ok());
    auto d = net::decodeCameraImage(*b);
    QVERIFY(d.ok());
    QCOMPARE(d->frame, 17L);
    QCOMPARE(d->stamp, 4.0);
    QCOMPARE(d->bgr.size(), f.left.size());
    QVERIFY2(cv::PSNR(d->bgr, f.left) > 25,
             std::to_string(cv::PSNR(d->bgr, f.left)).c_str());  // JPEG q90
  }

  void perception_roundTrip_keepsEveryField() {
    const auto r = test::perceptionResult(42, 7.25);
    auto d = net::decodePerception(net::encodePerception(r));
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->frame, 42L);
    QCOMPARE(d->stamp, 7.25);
    QCOMPARE(d->candidates.size(), r.candidates.size());
    QCOMPARE(d->candidates[1].base.x(), 2.0);
    QCOMPARE(d->candidates[0].face, true);
    QCOMPARE(d->candidates[0].color.bins, r.candidates[0].color.bins);
    QCOMPARE(d->candidates[0].face_rect, r.candidates[0].face_rect);
    QCOMPARE(d->tracks.size(), r.tracks.size());
    for (std::size_t i = 0; i < r.tracks.size(); ++i) {
      const auto &a = r.tracks[i], &b = d->tracks[i];
      QCOMPARE(b.id, a.id);
      QCOMPARE(b.state, a.state);
      QVERIFY(b.x == a.x);
      QVERIFY(b.P == a.P);
      QCOMPARE(b.color.bins, a.color.bins);
      QCOMPARE(b.face_seen, a.face_seen);
      QCOMPARE(b.candidate_index, a.candidate_index);
      QCOMPARE(b.bbox, a.bbox);
      QCOMPARE(b.attention, a.attention);
      QCOMPARE(b.interest, a.interest);
      QCOMPARE(b.last_seen, a.last_seen);
    }
    QCOMPARE(d->events.size(), std::size_t(1));
    QCOMPARE(d->events[0].type, core::TrackEventType::PersonDetected);
    QCOMPARE(d->events[0].predicted.y(), 2.1);
    QCOMPARE(d->interest.size(), std::size_t(1));
    const auto& tr = d->interest[0].trace;
    QCOMPARE(tr.inputs[0].terms[1].term, std::string("far"));
    QCOMPARE(tr.rules[0].firing, 0.5);
    QCOMPARE(tr.outputs[0].aggregated, r.interest[0].trace.outputs[0].aggregated);
    QCOMPARE(d->interest[0].angle_deg, 12.5);
    QCOMPARE(d->interest[0].approach, 0.35);
    QCOMPARE(d->timings.total, 21.0);
    QCOMPARE(d->background_frames, -1);  // likelihood source: no background status on the wire
    QVERIFY(!d->background_registering);
  }

  // The background source's status; a negative count on the wire is refused.
  void perception_backgroundStatus_roundTrips() {
    auto r = test::perceptionResult(3, 1.0);
    r.background_frames = 7;
    r.background_registering = true;
    auto d = net::decodePerception(net::encodePerception(r));
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->background_frames, 7);
    QVERIFY(d->background_registering);
    // Field 7 (BackgroundStatus) appended by hand: registered_frames (field 1) = −2, a
    // 10-byte varint; a later occurrence of a message field merges into the first.
    const std::string negative("\x3a\x0b\x08\xfe\xff\xff\xff\xff\xff\xff\xff\xff\x01", 13);
    auto bad = net::decodePerception(net::encodePerception(r) + negative);
    QVERIFY(!bad.ok());
    QVERIFY2(bad.message().find("registered_frames") != std::string::npos, bad.message().c_str());
  }

  void planViewMaps_quantised_withinHalfAStep_data() {
    QTest::addColumn<int>("bits");
    QTest::newRow("8 bit") << 8;
    QTest::newRow("16 bit") << 16;
  }
  void planViewMaps_quantised_withinHalfAStep() {
    QFETCH(int, bits);
    auto r = test::perceptionResult(1, 1.0);
    r.maps.height.at<float>(3, 4) = std::numeric_limits<float>::quiet_NaN();
    const auto bytes = net::encodePlanViewMaps(r.maps, 1.0, 1, {bits, 1});
    auto d = net::decodePlanViewMaps(bytes);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->grid.cell, 0.05);
    QCOMPARE(d->grid.yaw, 0.1);
    double lo, hi;
    cv::minMaxLoc(r.maps.occupancy, &lo, &hi);
    const double step = (hi - lo) / ((1 << bits) - 2);
    QVERIFY(cv::norm(d->occupancy, r.maps.occupancy, cv::NORM_INF) <= step / 2 + 1e-6);
    QVERIFY(std::isnan(d->height.at<float>(3, 4)));
    QCOMPARE(d->likelihood.size(), r.maps.likelihood.size());
    // A 640x480 pipeline's 200x200 maps: small enough for 15 Hz on 100 Mbit/s.
    QVERIFY(bytes.size() < std::size_t(3 * 40 * 50 * (bits / 8) + 200));
  }

  void faceCrops_roundTrip_decodesJpeg() {
    const auto r = test::perceptionResult(1, 1.0);
    auto d = net::decodeFaceCrops(net::encodeFaceCrops(r.faces, 1.0, 1));
    QVERIFY(d.ok());
    QCOMPARE(d->size(), std::size_t(1));
    QCOMPARE((*d)[0].track_id, 10);
    QCOMPARE((*d)[0].rect, r.faces[0].rect);
    QCOMPARE((*d)[0].bgr.size(), cv::Size(24, 24));
  }

  void telemetryValues_roundTrip() {
    net::RobotState s;
    s.stamp = 2.0;
    s.pose = {1, 2, 3};
    s.linear_velocity = 0.4;
    s.sonar = {0.5, 1.5, 2.5};
    s.active_skill = "LookForPerson";
    s.behaviours = {{"InspectAround", "running"}};
    s.emergency_stop = true;
    auto rs = net::decodeRobotState(net::encodeRobotState(s));
    QVERIFY(rs.ok());
    QCOMPARE(rs->sonar, s.sonar);
    QCOMPARE(rs->behaviours[0].state, std::string("running"));
    QCOMPARE(rs->active_skill, s.active_skill);
    QCOMPARE(rs->emergency_stop, true);
    QCOMPARE(rs->ptu_limits.pan_max, s.ptu_limits.pan_max);

    net::EventMessage e{3.0, "tracker", "PersonDetected", "person 3 detected", 3, {{"d", "1.2"}}};
    auto ed = net::decodeEvent(net::encodeEvent(e));
    QVERIFY(ed.ok());
    QCOMPARE(ed->data.at("d"), std::string("1.2"));
    QCOMPARE(ed->track_id, 3);

    net::LogMessage l{4.0, net::LogLevel::Warning, "slow frame", "pipeline", "x.cpp", 12};
    auto ld = net::decodeLog(net::encodeLog(l));
    QVERIFY(ld.ok());
    QCOMPARE(ld->level, net::LogLevel::Warning);
    QCOMPARE(ld->line, 12u);

    auto hb = net::decodeHeartbeat(net::encodeHeartbeat({"robot", 5.0, 4.0, 4.5}, 5.0));
    QVERIFY(hb.ok());
    QCOMPARE(hb->echo_receive_time, 4.5);

    net::Stats st;
    st.streams.push_back({"heed/maps", 15, 1e6, 100, 2, 1, 3.5, 7.5});
    st.recorder_dropped = 4;
    auto sd = net::decodeStats(net::encodeStats(st));
    QVERIFY(sd.ok());
    QCOMPARE(sd->streams[0].latency_p95, 7.5);
    QCOMPARE(sd->recorder_dropped, std::uint64_t(4));

    auto nd =
        net::decodeCommandNotice(net::encodeCommandNotice({1, "console-a", 9, "Ping", 0, ""}));
    QVERIFY(nd.ok());
    QCOMPARE(nd->client, std::string("console-a"));

    auto info = net::peekHeader(net::encodeLog(l));
    QVERIFY(info.ok());
    QCOMPARE(info->protocol_version, net::kProtocolVersion);
    QCOMPARE(info->stamp, 4.0);
  }

  void commands_everyKind_roundTrip() {
    const std::vector<net::CommandBody> bodies = {
        net::StartSkill{"FollowPerson", {{"distance", "0.8"}}},
        net::StopSkill{"FollowPerson"},
        net::EmergencyStop{true},
        net::SetFuzzySystem{"interest", "Engine: interest\n"},
        net::SetTerm{"interest", "distance", "near", {0, 0.5, 1.0}},
        net::SetParameter{"tracker.gate", "0.5"},
        net::GetConfig{},
        net::StartRecording{"session.mcap"},
        net::StopRecording{},
        net::Ping{123.5},
        net::Heartbeat{"console", 1, 0, 0}};
    std::uint64_t id = 1;
    for (const auto& b : bodies) {
      net::Command c{id++, "console-a", b};
      auto d = net::decodeCommand(net::encodeCommand(c));
      QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
      QCOMPARE(d->id, c.id);
      QCOMPARE(d->client, c.client);
      QCOMPARE(d->body.index(), b.index());
      QCOMPARE(net::describe(d->body), net::describe(b));
    }
    auto term =
        net::decodeCommand(net::encodeCommand({1, "c", net::SetTerm{"s", "v", "t", {1, 2}}}));
    QCOMPARE(std::get<net::SetTerm>(term->body).parameters, (std::vector<double>{1, 2}));
    auto function = net::decodeCommand(
        net::encodeCommand({2, "c", net::SetTerm{"s", "v", "t", {}, "exp(-x * y)"}}));
    QCOMPARE(std::get<net::SetTerm>(function->body).formula, std::string("exp(-x * y)"));
  }

  void replies_roundTrip() {
    net::Reply r = net::Reply::failure(7, net::ErrorCode::NotFound, "no skill named 'Dance'");
    auto d = net::decodeReply(net::encodeReply(r));
    QVERIFY(d.ok());
    QCOMPARE(d->id, std::uint64_t(7));
    QCOMPARE(d->code, net::ErrorCode::NotFound);
    QCOMPARE(d->message, r.message);
    net::Reply c = net::Reply::success(8);
    c.config =
        net::Config{{{"interest", "Engine: interest"}}, {{"k", "v"}}, {100, 100, 50, 40, 320, 240}};
    auto cd = net::decodeReply(net::encodeReply(c));
    QVERIFY(cd.ok() && cd->config);
    QCOMPARE(cd->config->systems[0].fll, std::string("Engine: interest"));
    QCOMPARE(cd->config->camera.width, 320);
    net::Reply p = net::Reply::success(9);
    p.pong = net::Pong{1, 2, 3};
    auto pd = net::decodeReply(net::encodeReply(p));
    QVERIFY(pd.ok() && pd->pong);
    QCOMPARE(pd->pong->send_time, 3.0);
  }

  void garbage_givesReadableErrors() {
    const std::string junk = "\xff\xff\xff\xff garbage";
    auto s = net::decodeSensorFrame(junk);
    QVERIFY(!s.ok());
    QVERIFY2(QString::fromStdString(s.message()).contains("SensorFrame"), s.message().c_str());
    auto c = net::decodeCommand(junk);
    QVERIFY(!c.ok());
    QVERIFY(QString::fromStdString(c.message()).contains("Command"));
    auto empty = net::decodeCommand("");
    QVERIFY(!empty.ok());
    QVERIFY2(QString::fromStdString(empty.message()).contains("protocol version 0"),
             empty.message().c_str());
    auto nobody = net::decodeCommand(net::encodeCommand({5, "c", net::GetConfig{}}).substr(0, 4));
    QVERIFY(!nobody.ok());
    auto sf = net::decodeSensorFrame("");
    QVERIFY(!sf.ok());
    QVERIFY2(QString::fromStdString(sf.message()).contains("neither stereo nor RGB-D"),
             sf.message().c_str());
  }
};

QTEST_APPLESS_MAIN(TestCodecs)
#include "tst_codecs.moc"
