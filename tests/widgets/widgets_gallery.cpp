// Renders each console view with realistic data into PNG files in the folder given:
// the five-people RGB-D frame through the perception pipeline (maps, candidates, tracks), the
// interest rule base on those people (their face attention set by hand: their backs are
// turned, so the frame itself gives none), and plausible robot, link and command states;
// then the simulator's "interest" scenario (sim_*.png): seven seconds of stereo frames with
// verified faces, real attention and interest, the robot's sonars, odometry and PTU.
//   widgets_gallery OUT_DIR
#include <cstdio>
#include <tuple>

#include <QApplication>
#include <QDir>
#include <QTableView>

#include <opencv2/imgcodecs.hpp>

#include "core/fuzzy/fll/fll_importer.h"
#include "core/pipeline/perception_pipeline.h"
#include "net/protocol.h"
#include "robot/sim/sim_world.h"
#include "support/every_term_fll.h"
#include "support/resources.h"
#include "widgets/camera_view.h"
#include "widgets/fuzzy_inspector.h"
#include "widgets/link_view.h"
#include "widgets/membership_editor.h"
#include "widgets/membership_plot.h"
#include "widgets/people_model.h"
#include "widgets/people_view.h"
#include "widgets/plan_view_map_view.h"
#include "widgets/robot_view.h"
#include "widgets/skills_panel.h"

using namespace heed;

namespace {

bool loadFivePeople(core::SensorFrame& f) {
  const std::string dir = std::string(HEED_SHARED_DATA) + "/rgbd/five_people/";
  cv::FileStorage fs(dir + "meta.yaml", cv::FileStorage::READ);
  if (!fs.isOpened()) return false;
  f.kind = core::FrameKind::Rgbd;
  f.color = cv::imread(dir + "color.png", cv::IMREAD_COLOR);
  f.depth = cv::imread(dir + "depth.png", cv::IMREAD_UNCHANGED);
  const cv::FileNode k = fs["intrinsics"];
  f.rgbd.intrinsics = {double(k["fx"]), double(k["fy"]), double(k["cx"]),
                       double(k["cy"]), int(k["width"]), int(k["height"])};
  f.rgbd.depth_scale = double(k["depth_scale"]);
  std::vector<double> plane;
  fs["ground_plane"]["coefficients"] >> plane;
  if (plane.size() != 4 || f.color.empty()) return false;
  f.has_camera_pose = true;
  f.camera_to_base = core::cameraToBaseFromGroundPlane({plane[0], plane[1], plane[2], plane[3]});
  return true;
}

void save(QWidget& w, const QString& dir, const QString& name, QSize size) {
  w.hide();
  w.resize(size);
  w.show();
  QApplication::processEvents();
  if (w.size() != size)
    std::fprintf(stderr, "%s: %dx%d instead of %dx%d (minimum %dx%d)\n", qPrintable(name),
                 w.width(), w.height(), size.width(), size.height(), w.minimumSizeHint().width(),
                 w.minimumSizeHint().height());
  const QString path = QDir(dir).filePath(name + QStringLiteral(".png"));
  if (!w.grab().save(path))
    std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
  else
    std::printf("%s\n", qPrintable(path));
}

// The frame through the pipeline a few times (tracks with a covariance), the people then
// confirmed with hand-set attention and their interest evaluated.
bool perceive(core::SensorFrame& frame, const core::InterestEstimator& estimator,
              core::PerceptionResult& result) {
  core::PerceptionOptions options;
  options.interest_file = heed::test::interestFll();
  options.plan_view.grid.x_max = 10.0;
  options.plan_view.z_max = 10.0;
  auto pipeline = core::PerceptionPipeline::create(options);
  if (!pipeline.ok()) return std::fprintf(stderr, "%s\n", pipeline.message().c_str()), false;
  for (int i = 0; i < 8; ++i) {  // a few frames, so that tracks exist and have a covariance
    frame.stamp = 0.1 * i;
    if (auto s = pipeline->process(frame, result); !s.ok())
      return std::fprintf(stderr, "%s\n", s.message().c_str()), false;
  }
  result.maps.occupancy = result.maps.occupancy.clone();
  result.maps.height = result.maps.height.clone();
  result.maps.likelihood = result.maps.likelihood.clone();
  // Their backs are turned: give them face attention by hand, confirm them and evaluate.
  const double attention[] = {0.9, 0.3, 0.6, 0.1, 0.75, 0.5, 0.5};
  for (size_t i = 0; i < result.tracks.size(); ++i) {
    result.tracks[i].state = core::TrackState::Confirmed;
    result.tracks[i].attention = attention[i % 7];
    result.tracks[i].x.tail<2>() = Eigen::Vector2d(0.3, 0.1 * double(i) - 0.2);  // walking
  }
  estimator.evaluateFrame(result.tracks, result.interest);
  return true;
}

void renderMaps(const core::SensorFrame& frame, const core::PerceptionResult& result, int selected,
                const QString& out) {
  for (auto [display, name, size] :
       {std::tuple{widgets::MapDisplay::SideBySide, "plan_view_side_by_side", QSize(1500, 620)},
        std::tuple{widgets::MapDisplay::Likelihood, "plan_view_likelihood", QSize(760, 820)},
        std::tuple{widgets::MapDisplay::Occupancy, "plan_view_occupancy", QSize(760, 820)}}) {
    widgets::PlanViewMapView plan;
    widgets::CameraFov fov;
    fov.known = true;
    fov.horizontal = widgets::horizontalFov(frame.rgbd.intrinsics.fx, frame.rgbd.intrinsics.width);
    fov.range = 10.0;
    plan.setCameraFov(fov);
    plan.setPerception(result, {});
    plan.selectPerson(selected);
    plan.setDisplay(display);
    save(plan, out, QString::fromLatin1(name), size);
  }
}

void renderPeople(const core::SensorFrame& frame, const core::PerceptionResult& result,
                  int selected, const QString& out) {
  widgets::CameraView camera;
  camera.setImage(frame.color);
  camera.setResult(result);
  camera.selectPerson(selected);
  save(camera, out, QStringLiteral("camera_view"), {800, 600});

  widgets::PeopleModel people_model;
  people_model.setResult(result);
  widgets::PeopleView people(&people_model);
  people.selectPerson(selected);
  save(people, out, QStringLiteral("people_view"), {720, 320});
}

void renderFuzzy(const core::InterestEstimator& estimator, const core::PerceptionResult& result,
                 int selected, const QString& out) {
  widgets::FuzzyInspector inspector;
  inspector.setSystem(estimator.system().snapshot()->spec());
  for (int t = 0; t < 40; ++t) {  // some history: interest drifting as people move
    auto reports = result.interest;
    for (auto& r : reports)
      r.interest = std::clamp(r.interest + 0.1 * std::sin(0.2 * t + r.track_id), 0.0, 1.0);
    inspector.setReports(0.5 * t, reports);
  }
  inspector.setReports(20.0, result.interest);
  inspector.selectPerson(selected);
  save(inspector, out, QStringLiteral("fuzzy_inspector"), {1200, 820});

  widgets::MembershipEditor editor;
  auto fll = core::fuzzy::readTextFile(heed::test::interestFll());
  editor.setRobotSystem(QString::fromStdString(fll.value()), 3);
  editor.selectTerm(QStringLiteral("Distance"), QStringLiteral("Medium"));
  if (!result.interest.empty()) editor.setPersonInputs(result.interest.front());
  save(editor, out, QStringLiteral("membership_editor"), {820, 560});
  auto spec = editor.workingSpec();
  editor.importFll(QString::fromStdString(fll.value())
                       .replace(QStringLiteral("Medium Triangle 1.000 2.000 3.500"),
                                QStringLiteral("Medium Triangle 1.000 2.600 3.500")));
  editor.apply();
  editor.onRefused(QStringLiteral("Distance/Medium: refused while a skill uses the system"));
  save(editor, out, QStringLiteral("membership_editor_refused"), {820, 560});
  widgets::MembershipEditor every;  // all 21 term types of fuzzylite 6
  every.setRobotSystem(QString::fromLatin1(test::kEveryTermFll), 1);
  every.selectTerm(QStringLiteral("x"), QStringLiteral("K"));
  save(every, out, QStringLiteral("membership_editor_every_term"), {820, 560});
  every.selectTerm(QStringLiteral("sugeno"), QStringLiteral("curve"));
  save(every, out, QStringLiteral("membership_editor_sugeno"), {820, 560});
}

void renderRobot(int selected, const QString& out) {
  widgets::RobotView robot;
  net::RobotState state;
  state.sonar = {2.1, 1.4, 0.9, 0.45, 3.2, 5.0, 5.0, 1.1, 0.8, 5.0, 5.0, 5.0, 4.1, 5.0, 2.2, 1.9};
  state.ptu = {0.35, -0.1};
  state.active_skill = "FollowPerson";
  state.behaviours = {{"PDetectorTracker", "running"},
                      {"FixatePoint", "running"},
                      {"ApproachTarget", "running"},
                      {"InspectAround", "idle"}};
  for (int i = 0; i <= 60; ++i) {
    state.pose = {0.05 * i, 0.6 * std::sin(0.05 * i), std::atan(0.6 * std::cos(0.05 * i))};
    state.linear_velocity = 0.4;
    robot.setState(state);
  }
  save(robot, out, QStringLiteral("robot_view"), {720, 460});
  state.emergency_stop = true;
  robot.setState(state);
  save(robot, out, QStringLiteral("robot_view_estop"), {720, 460});

  widgets::SkillsPanel skills;
  skills.setLinkUp(true);
  skills.setSelectedPerson(selected);
  skills.setCommandState(QStringLiteral("LookForPerson"), widgets::CommandState::Ok);
  skills.setCommandState(QStringLiteral("FollowPerson"), widgets::CommandState::Refused,
                         QStringLiteral("track 9 is not confirmed"));
  skills.setCommandState(QStringLiteral("FacePerson"), widgets::CommandState::Pending);
  save(skills, out, QStringLiteral("skills_panel"), {420, 640});
  skills.setLinkUp(false);
  save(skills, out, QStringLiteral("skills_panel_link_down"), {420, 640});
}

void renderLink(const QString& out) {
  widgets::LinkView link;
  link.setEndpoint(QStringLiteral("tcp://robot.local:5556"));
  net::LinkStatus status;
  status.up = true;
  status.rtt_ms = 1.8;
  status.heartbeats_sent = 240;
  status.heartbeats_answered = 238;
  link.setLinkStatus(status);
  link.setEndToEndLatency(6.4);
  net::Stats stats;
  stats.perception_rate = 25.3, stats.perception_p50 = 38.8, stats.perception_p95 = 46.0;
  stats.streams = {{"heed/image", 30.0, 750000, 7200, 0, 0, 1.1, 2.3},
                   {"heed/maps", 15.0, 175000, 3600, 12, 2, 2.0, 4.9},
                   {"heed/perception", 30.0, 240000, 7200, 0, 0, 0.9, 1.8},
                   {"heed/robot_state", 10.0, 4000, 2400, 0, 0, 0.5, 1.0}};
  link.setStats(stats);
  link.setProtocolVersions(2, net::kProtocolVersion);
  save(link, out, QStringLiteral("link_view"), {760, 420});
}

// The simulator's interest scenario, run for a few seconds through the pipeline; the views
// are fed every frame as the console would (trails, history), then saved.
bool renderSimulation(const QString& out) {
  auto world = robot::sim::SimWorld::load(
      std::string(HEED_SOURCE_DIR) + "/resources/scenarios/interest.scn", {}, 606);
  if (!world.ok()) return std::fprintf(stderr, "%s\n", world.message().c_str()), false;
  robot::sim::SimWorld& w = **world;
  core::PerceptionOptions o;
  o.interest_file = heed::test::interestFll();
  o.mount = w.scenario().camera.mount;
  auto pipeline = core::PerceptionPipeline::create(o);
  if (!pipeline.ok()) return std::fprintf(stderr, "%s\n", pipeline.message().c_str()), false;
  widgets::PlanViewMapView plan;
  widgets::CameraView camera;
  widgets::PeopleModel people_model;
  widgets::FuzzyInspector inspector;
  widgets::RobotView robot;
  inspector.setSystem(pipeline->interestEstimator()->system().snapshot()->spec());
  std::vector<widgets::SonarMount> mounts;
  for (const auto& m : w.sonarPoses()) mounts.push_back({m.x, m.y, m.angle});
  robot.setSonarMounts(mounts);
  core::PerceptionResult result;
  const double dt = 1.0 / w.scenario().camera.rate;
  for (int i = 0; i < 105; ++i) {
    w.step(dt);
    auto frame = w.render();
    if (!frame.ok()) return std::fprintf(stderr, "%s\n", frame.message().c_str()), false;
    if (auto st = pipeline->process(frame->frame, result); !st.ok())
      return std::fprintf(stderr, "%s\n", st.message().c_str()), false;
    widgets::CameraFov fov;
    fov.known = true;
    fov.heading = frame->frame.ptu.pan;
    fov.horizontal = w.scenario().camera.hfov;
    plan.setCameraFov(fov);
    plan.setPerception(result, frame->frame.odom_pose);
    camera.setImage(frame->frame.image());
    camera.setResult(result);
    people_model.setResult(result);
    inspector.setReports(result.stamp, result.interest);
    net::RobotState state;
    state.pose = w.odometry().pose;
    state.sonar = w.sonars().ranges;
    state.ptu = w.ptuState().angles;
    state.active_skill = "LookForPerson";
    state.behaviours = {{"InspectAround", "running"}, {"PDetectorTracker", "running"}};
    robot.setState(state);
  }
  int selected = -1;
  double best = -1;
  for (const auto& r : result.interest)
    if (r.interest > best) best = r.interest, selected = r.track_id;
  plan.selectPerson(selected);
  camera.selectPerson(selected);
  inspector.selectPerson(selected);
  plan.setDisplay(widgets::MapDisplay::SideBySide);
  save(plan, out, QStringLiteral("sim_plan_view"), {1500, 560});
  save(camera, out, QStringLiteral("sim_camera_view"), {640, 480});
  widgets::PeopleView people(&people_model);
  people.selectPerson(selected);
  save(people, out, QStringLiteral("sim_people_view"), {720, 240});
  save(inspector, out, QStringLiteral("sim_fuzzy_inspector"), {1200, 820});
  save(robot, out, QStringLiteral("sim_robot_view"), {720, 460});
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: widgets_gallery OUT_DIR\n");
    return 2;
  }
  const QString out = QString::fromLocal8Bit(argv[1]);
  QDir().mkpath(out);
  core::SensorFrame frame;
  if (!loadFivePeople(frame)) {
    std::fprintf(stderr, "cannot load the five-people frame from %s\n", HEED_SHARED_DATA);
    return 1;
  }
  auto estimator = core::InterestEstimator::fromFile(heed::test::interestFll());
  core::PerceptionResult result;
  if (!estimator.ok() || !perceive(frame, *estimator, result)) return 1;
  const int selected = result.tracks.empty() ? -1 : result.tracks.front().id;
  renderMaps(frame, result, selected, out);
  renderPeople(frame, result, selected, out);
  renderFuzzy(*estimator, result, selected, out);
  renderRobot(selected, out);
  renderLink(out);
  return renderSimulation(out) ? 0 : 1;
}
