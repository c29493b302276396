#pragma once
// The reader behind parseScenario() (robot/sim/scenario.h), internal to the scenario parser:
// lines are split into keyword, positional words and key=value pairs, ${param}s substituted,
// includes followed, and each keyword handed to its handler through one table
// (scenario_reader.cpp); the scene keywords live in scenario_keywords.cpp, the people and
// their paths in scenario_people.cpp. Every error names the file and line.
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "robot/sim/scenario.h"

namespace heed::robot::sim::detail {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::uint64_t kMaxScenarioBytes = 4u << 20;  // scenarios are kilobytes
constexpr long kMaxSweepRuns = 100000;                 // far above the runs of any evaluation

struct Line {
  std::string file;
  int number = 0;
  std::string keyword;
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> kv;
  std::string where() const { return file + ":" + std::to_string(number) + ": "; }
};

class ScenarioReader {
 public:
  ScenarioReader(std::string base_dir, const ScenarioParams& overrides)
      : base_dir_(std::move(base_dir)), overrides_(overrides) {
    reseed();
  }

  core::Status readText(const std::string& text, const std::string& file, int depth);
  core::Result<Scenario> finish(const std::string& file);

 private:
  using Handler = core::Status (ScenarioReader::*)(const Line&);
  core::Result<Line> splitLine(const std::string& raw, const std::string& file, int number);
  core::Status include(const Line& line, int depth);
  core::Status handle(const Line& l);
  static std::string restOf(const Line& l);

  // Sweeps multiply: a few lines can ask for more runs than any evaluation makes (and than
  // expandSweeps could hold). Refused before anything is expanded.
  core::Status checkSweepRuns(const std::string& file) const;
  // rand() depends on the scenario seed (or the "seed" override) and the other overrides, so
  // run k of a sweep differs from run k+1 but repeats exactly.
  void reseed();
  std::string declaredParams() const;
  core::Result<std::string> substitute(const std::string& s, const std::string& file, int number);
  std::string resolve(const std::string& name, const std::vector<std::string>& subdirs) const;
  // --- key access --------------------------------------------------------------------
  core::Status checkKeys(const Line& l, const std::vector<std::string>& known,
                         size_t max_positional);
  static const std::string* find(const Line& l, const std::string& key);
  core::Status num(const Line& l, const std::string& key, double& out, bool required = false,
                   double scale = 1.0);
  core::Status flag(const Line& l, const std::string& key, bool& out);
  core::Status colour(const Line& l, const std::string& key, Eigen::Vector3f& out);
  core::Status texture(const Line& l, const std::string& key, std::string& out,
                       const std::vector<std::string>& dirs);
  core::Status material(const Line& l, const std::string& prefix, Material& m);
  static std::vector<std::string> materialKeys(const std::string& prefix);
  static std::vector<std::string> plus(std::vector<std::string> a,
                                       const std::vector<std::string>& b);
  core::Result<std::string> name(const Line& l);

  // Keyword handlers (scenario_keywords.cpp, scenario_people.cpp).
  core::Status onScenario(const Line& l);
  core::Status onExperiment(const Line& l);
  core::Status onDescription(const Line& l);
  core::Status onSeedOrDuration(const Line& l);
  core::Status onParam(const Line& l);
  core::Status onLet(const Line& l);
  core::Status onSweep(const Line& l);
  core::Status onCamera(const Line& l);
  core::Status onRobot(const Line& l);
  core::Status onLight(const Line& l);
  core::Status onBrightness(const Line& l);
  core::Status onSurface(const Line& l);
  core::Status onRoomOrWall(const Line& l);
  core::Status onBox(const Line& l);
  core::Status onAppearance(const Line& l);
  core::Status handlePerson(const Line& l);
  core::Status handleWaypoint(const Line& l);
  core::Status checkPath(const PersonSpec& p, const std::string& file) const;

  std::string base_dir_;
  ScenarioParams overrides_;
  ScenarioParams params_;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> appearances_;
  std::set<std::string> lets_;
  std::mt19937_64 rng_{1};
  Scenario sc_;
};

}  // namespace heed::robot::sim::detail
