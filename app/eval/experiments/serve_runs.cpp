#include "app/eval/experiments/serve_runs.h"

#include <algorithm>
#include <cstdio>
#include <functional>

#include "app/eval/experiments/skill_runs.h"

namespace heed::app::eval {

namespace {

constexpr double kGate = 0.5;  // m, track ↔ person

const robot::sim::PersonTruth* personP0(const robot::sim::WorldTruth& w) {
  for (const auto& p : w.people)
    if (p.name == "P0") return &p;
  return w.people.empty() ? nullptr : &w.people.front();
}

// The protocol's state machine: which skill runs, which track it serves, what was scored.
struct ServeScript {
  ServeRun& out;
  const RunSettings& settings;
  std::string skill;
  std::map<std::string, std::string> skill_arguments;
  double look_near;
  int served_track = -1;
  bool serving = false;
  bool p0_arrived = false;

  std::vector<net::CommandBody> onEvent(const net::EventMessage& e) {
    const std::string from = e.data.count("skill") ? e.data.at("skill") : "";
    if (from == "LookForPerson" && e.type == "PersonFound" && e.track_id >= 0) {
      if (!out.found) out.t_found = e.stamp;
      out.found = true;
      served_track = e.track_id;
      serving = true;
      auto args = skill_arguments;
      args["track_id"] = std::to_string(e.track_id);
      return startSkill(skill, args);
    }
    if (from == skill && e.type == "SkillFailed" && serving) {
      ++out.restarts;
      if (settings.verbose)
        std::fprintf(stderr, "    %.2f s restart: %s\n", e.stamp, e.text.c_str());
      serving = false;
      return startSkill("LookForPerson", lookArguments(settings, look_near));
    }
    return {};
  }

  bool afterFrame(const FrameContext& f) {
    out.collisions = f.truth.world.collisions_total;
    const auto* p0 = personP0(f.truth.world);
    if (!p0 || !p0->present) return true;
    // Scored from PersonFound, or from when P0 first came nearer than look_near if that was
    // earlier: a Look For Person that is late (or never finds P0) costs frames.
    p0_arrived = p0_arrived || p0->distance < look_near;
    if (!out.found && !p0_arrived) return true;
    ++out.served;
    bool on_p0 = false;
    for (const auto& t : f.result.tracks)
      if (t.id == served_track && t.state == core::TrackState::Confirmed && serving)
        on_p0 = (t.base - p0->pos_base).norm() <= kGate;
    out.tracked += on_p0;
    out.on_p0_at_end = on_p0;
    const auto idx = static_cast<size_t>(p0->id);
    if (idx < f.truth.views.size() && f.truth.views[idx].in_view) ++out.in_view;
    out.distances.push_back(p0->distance);
    out.min_distance =
        out.min_distance < 0 ? p0->distance : std::min(out.min_distance, p0->distance);
    return true;
  }
};

}  // namespace

ServeRun serveRun(const std::string& path, const robot::sim::ScenarioParams& params,
                  const RunSettings& settings, const std::string& skill,
                  const std::map<std::string, std::string>& skill_arguments, double look_near) {
  ServeRun r;
  r.subject = paramText(params, "subject");
  r.run = paramText(params, "run");
  ServeScript s{r, settings, skill, skill_arguments, look_near};
  SkillScript script;
  script.skill = "LookForPerson";
  script.arguments = lookArguments(settings, look_near);
  script.after = [&](const FrameContext& f) { return s.afterFrame(f); };
  script.on_event = [&](const net::EventMessage& e) { return s.onEvent(e); };
  script.quick_seconds = 12.0;
  auto outcome = skillRun(path, params, settings, script);
  if (!outcome)
    r.error = outcome.message();
  else
    r.frames = outcome->frames;
  if (settings.verbose)
    std::fprintf(
        stderr,
        "  %s subject=%s run=%s: found at %.2f s, tracked %.1f %% of %ld frames, %d restart(s), "
        "%d collision(s)%s\n",
        skill.c_str(), r.subject.c_str(), r.run.c_str(), r.t_found, r.trackedPercent(), r.served,
        r.restarts, r.collisions, r.on_p0_at_end ? "" : ", not on P0 at the end");
  return r;
}

std::vector<ServeRun> serveRuns(const std::string& path, const robot::sim::Scenario& sc,
                                const RunSettings& settings, const std::string& skill,
                                const std::map<std::string, std::string>& skill_arguments,
                                double look_near, const std::string& variant_param) {
  auto [slots, thrown] =
      runPlanned<ServeRun>(sc, settings, [&](const robot::sim::ScenarioParams& p, std::size_t) {
        ServeRun r = serveRun(path, p, settings, skill, skill_arguments, look_near);
        if (!variant_param.empty()) r.variant = paramText(p, variant_param);
        return r;
      });
  for (size_t i = 0; i < slots.size(); ++i)
    if (!thrown[i].empty()) slots[i].error = thrown[i];
  return slots;
}

ServeTally tallyRuns(const std::vector<ServeRun>& all, const std::string& variant,
                     bool no_collision) {
  ServeTally t;
  for (const auto& r : all) {
    if (!variant.empty() && r.variant != variant) continue;
    if (!r.error.empty()) {
      ++t.failed;
      if (t.first_error.empty()) t.first_error = r.error;
      continue;
    }
    ++t.runs;
    t.succeeded += r.succeeded(no_collision);
    t.restarts += r.restarts;
    t.collisions += r.collisions;
    t.tracked.push_back(r.trackedPercent());
    t.in_view.push_back(r.served ? 100.0 * r.in_view / r.served : 0);
  }
  return t;
}

}  // namespace heed::app::eval
