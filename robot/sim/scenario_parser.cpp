// The .scn scenario format's entry points (resources/scenarios/README.md); the reader itself
// is robot/sim/scenario_reader.h.
#include <filesystem>

#include "core/io/bounded_file.h"
#include "robot/sim/scenario.h"
#include "robot/sim/scenario_reader.h"

namespace heed::robot::sim {

namespace fs = std::filesystem;
using core::makeError;
using detail::kDeg;

core::Status CameraSpec::validate() const {
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    return makeError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range");
  if (!(hfov > 10 * kDeg && hfov < 170 * kDeg))
    return makeError("hfov must be between 10 and 170 degrees");
  if (!(baseline > 0 && baseline < 2)) return makeError("baseline must be in (0, 2) m");
  if (!(noise >= 0 && noise < 64)) return makeError("noise must be in [0, 64) grey levels");
  if (!(depth_noise >= 0) || !(depth_max > 0.5))
    return makeError("depth_noise ≥ 0 and depth_max > 0.5 m needed");
  if (!(rate > 0 && rate <= 200)) return makeError("rate must be in (0, 200] Hz");
  return mount.validate();
}

core::Result<Scenario> parseScenario(const std::string& text, const std::string& file,
                                     const std::string& base_dir, const ScenarioParams& overrides) {
  detail::ScenarioReader reader(base_dir, overrides);
  if (auto st = reader.readText(text, file, 0); !st) return st.error();
  return reader.finish(file);
}

core::Result<Scenario> loadScenario(const std::string& path, const ScenarioParams& overrides,
                                    uint64_t seed) {
  if (seed == 0) return loadScenario(path, overrides);
  ScenarioParams p = overrides;
  p["seed"] = std::to_string(seed);
  return loadScenario(path, p);
}

core::Result<Scenario> loadScenario(const std::string& path, const ScenarioParams& overrides) {
  auto text = core::readBoundedFile(path, detail::kMaxScenarioBytes, "scenario file");
  if (!text) return text.error();
  const fs::path p(path);
  return parseScenario(*text, p.filename().string(), p.parent_path().string(), overrides);
}

std::vector<ScenarioParams> expandSweeps(const Scenario& scenario) {
  std::vector<ScenarioParams> out{{}};
  for (const auto& s : scenario.sweeps) {
    std::vector<ScenarioParams> next;
    for (const auto& base : out)
      for (const auto& v : s.values) {
        ScenarioParams p = base;
        p[s.param] = v;
        next.push_back(p);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace heed::robot::sim
