#pragma once
// Scenario: the description of one simulated experiment (room, furniture, people and their
// scripts, robot, camera, lighting), as read from a .scn file (format in
// resources/scenarios/README.md). Plain values; the parser is pure and thread-safe.
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"
#include "core/geometry/frames.h"
#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"

namespace heed::robot::sim {

// Parameter overrides, e.g. {{"d", "2.5"}, {"run", "3"}, {"subject", "1"}}.
using ScenarioParams = std::map<std::string, std::string>;

enum class Pattern { Plain, Stripes, Checks, Texture };

struct Material {
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};   // linear RGB 0..1 (tint of the texture)
  Eigen::Vector3f color2{0.2f, 0.2f, 0.2f};  // second colour of stripes / checks
  Pattern pattern = Pattern::Plain;
  double pattern_scale = 0.08;  // m, stripe / check period
  std::string texture;          // resolved file path ("" = none); grey or colour image
  double texture_scale = 1.0;   // m covered by one texture tile
};

struct WallSpec {
  std::string name;
  Eigen::Vector2d a{0, 0}, b{0, 0};  // m, centre line end points in odom
  double height = 2.6, thickness = 0.12;
  Material material;
  int line = 0;
};

// Furniture, doors, coat stands: a box standing on the floor (or raised by z0), rotated
// about z.
struct BoxSpec {
  std::string name;
  std::string kind;  // "box", "door", "coatstand"
  Eigen::Vector2d center{0, 0};
  Eigen::Vector3d size{0.5, 0.5, 0.75};  // m (x, y, z in the box frame)
  double z0 = 0, yaw = 0;
  Material material;
  int line = 0;
};

enum class Facing { Path, Robot, Away, Angle };

// Everything a waypoint says (speed, facing, look, interact) holds on the way TO it and while
// pausing there.
struct Waypoint {
  Eigen::Vector2d pos{0, 0};     // m in odom
  double speed = 1.0;            // m/s on the way to this waypoint
  double pause = 0;              // s standing here after arriving
  Facing facing = Facing::Path;  // body orientation (Path: along the motion)
  double facing_angle = 0;       // rad in odom, for Facing::Angle
  bool look_at_robot = false;  // head turns to the robot camera (inherited from the last waypoint)
  int interact = -1;           // wants-to-interact: -1 = as before, 0, 1
  int line = 0;
};

struct PersonSpec {
  std::string name;
  double height = 1.75;  // m, 1.5 … 1.95
  double width = 1.0;    // build factor (0.85 … 1.15)
  std::string face;      // resolved path of the face photo crop
  bool face_flip = false;
  Eigen::Vector3f face_tint{1, 1, 1};
  Eigen::Vector3f hair{0.15f, 0.1f, 0.07f};
  Material shirt, pants;
  Eigen::Vector3f shoes{0.1f, 0.1f, 0.1f};
  Eigen::Vector2d start{0, 0};
  double start_time = 0;       // s, appears (and starts walking) then
  double end_time = 1e30;      // s, leaves the scene then (as through the door)
  double start_facing = 0;     // rad in odom (used until the first waypoint decides)
  bool loop = false;           // walk the path again and again
  bool interact = false;       // initial wants-to-interact label
  bool look_at_robot = false;  // initial head mode
  std::vector<Waypoint> path;
  int line = 0;
};

struct LightChange {
  double time = 0;    // s, starts
  double factor = 1;  // brightness multiplier reached at time + ramp
  double ramp = 0;    // s, 0 = sudden
};

struct LightSpec {
  double ambient = 0.55, directional = 0.5;
  double azimuth = 0.6, elevation = 0.9;  // rad, direction towards the light
  std::vector<LightChange> changes;
};

struct CameraSpec {
  bool rgbd = false;
  int width = 320, height = 240;
  double hfov = 60.0 * std::numbers::pi / 180.0;  // rad
  double baseline = 0.12;                         // m
  double noise = 2.0;                             // grey levels, sigma of Gaussian pixel noise
  double depth_noise = 0.0015;                    // RGB-D: sigma = depth_noise · Z² (m)
  double depth_max = 8.0;                         // m, RGB-D range (0 beyond)
  bool depth_float = false;                       // RGB-D: CV_32FC1 metres instead of CV_16UC1 mm
  double rate = 15.0;                             // Hz, nominal frame rate
  core::CameraMount mount;  // left (reference) camera on the PTU; default PTU axes 1.0 m high
  core::Status validate() const;
};

struct RobotSpec {
  core::Pose2D pose;  // start pose in odom
  PlatformLimits limits;
  double odom_scale_error = 0.01;  // relative, fixed per run (drawn from the seed)
  double odom_noise = 0.01;        // relative random walk per metre / radian
  core::PtuAngles ptu;             // start angles
  PtuSpeed ptu_speed;
  double sonar_noise = 0.01;  // m, sigma
  double sonar_max = 5.0;     // m
};

struct Sweep {
  std::string param;
  std::vector<std::string> values;
};

struct Scenario {
  std::string name;        // "candidates-at-distance"
  std::string experiment;  // "table1", "table2", "table3", "table4", "table5", "interest", "mot", …
  std::string description;
  std::string file;  // the .scn path it was read from
  uint64_t seed = 1;
  double duration = 30;       // s
  ScenarioParams params;      // after overrides
  std::vector<Sweep> sweeps;  // what the evaluator should run (Cartesian product)
  CameraSpec camera;
  RobotSpec robot;
  LightSpec light;
  Material floor;
  Material ceiling;
  double ceiling_height = 2.8;
  std::vector<WallSpec> walls;
  std::vector<BoxSpec> boxes;
  std::vector<PersonSpec> people;
};

// Every person enters (and starts walking) `seconds` later than the scenario says, and the
// scenario lasts as much longer, so the people's part of it is unchanged: the room is empty
// meanwhile (e.g. for the background candidate source to register it).
void delayPeople(Scenario& scenario, double seconds);

// How much later the people enter: `seconds` plus `camera_frames` periods of the scenario's
// camera (a registration phase is counted in frames, the scenario knows their rate).
struct PeopleDelay {
  double seconds = 0;
  double camera_frames = 0;
  double in(const Scenario& scenario) const;  // the total in seconds
};

// Reads a scenario file. Errors name the file, the line and the problem, e.g.
// "look.scn:12: unknown key 'sped' for 'waypoint' (known: x y speed pause face look interact)".
// Overrides replace the file's `param` defaults; an override of an undeclared param is an error.
core::Result<Scenario> loadScenario(const std::string& path, const ScenarioParams& overrides = {});
// loadScenario with the "seed" override set to `seed` (0 = the scenario's own seed).
core::Result<Scenario> loadScenario(const std::string& path, const ScenarioParams& overrides,
                                    uint64_t seed);
// Same from text; `file` is used in messages and `base_dir` to resolve textures and faces.
core::Result<Scenario> parseScenario(const std::string& text, const std::string& file,
                                     const std::string& base_dir,
                                     const ScenarioParams& overrides = {});

// Every combination of the scenario's sweeps (the runs the evaluator should make); one empty
// map when it has none.
std::vector<ScenarioParams> expandSweeps(const Scenario& scenario);

}  // namespace heed::robot::sim
