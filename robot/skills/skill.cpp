#include "robot/skills/skill.h"

#include <charconv>
#include <cmath>

namespace heed::robot {

const char* toString(SkillStatus s) {
  switch (s) {
    case SkillStatus::Idle:
      return "idle";
    case SkillStatus::Running:
      return "running";
    case SkillStatus::Succeeded:
      return "succeeded";
    case SkillStatus::Failed:
      return "failed";
    case SkillStatus::Halted:
      return "halted";
  }
  return "?";
}

namespace {
std::vector<std::string> withExtra(std::vector<std::string> base, std::vector<std::string> extra) {
  base.insert(base.end(), extra.begin(), extra.end());
  return base;
}
}  // namespace

Skill::Skill(std::string name, std::string service, double rate_hz,
             std::vector<SkillParameter> params, std::vector<std::string> extra_services)
    : Agent(std::move(name), withExtra({"skill", std::move(service), "perception"}, extra_services),
            rate_hz),
      params_(std::move(params)) {}

SkillStatus Skill::status() const {
  std::lock_guard lk(mu_);
  return status_;
}

std::string Skill::statusText() const {
  std::lock_guard lk(mu_);
  return text_;
}

core::Result<SkillArguments> Skill::validate(
    const std::map<std::string, std::string>& given) const {
  SkillArguments out;
  for (const auto& p : params_) out[p.name] = p.value;
  for (const auto& [key, text] : given) {
    const SkillParameter* p = nullptr;
    for (const auto& q : params_)
      if (q.name == key) p = &q;
    if (!p) {
      std::string names;
      for (const auto& q : params_) names += (names.empty() ? "" : ", ") + q.name;
      return core::makeError(name() + " has no parameter '" + key +
                             "' (it has: " + (names.empty() ? "none" : names) + ")");
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
      return core::makeError(name() + ": " + key + " = '" + text + "' is not a number");
    if (v < p->min || v > p->max)
      return core::makeError(name() + ": " + key + " = " + text + " is outside [" +
                             std::to_string(p->min) + ", " + std::to_string(p->max) + "] " +
                             p->unit);
    out[key] = v;
  }
  return out;
}

double Skill::number(const char* key) const {
  auto it = args_.find(key);
  return it == args_.end() ? NAN : it->second;
}

void Skill::event(const std::string& type, const std::string& text, double now, int track_id) {
  AgentMessage m = message(msg::kEvent, now);
  m.texts["type"] = type;
  m.texts["text"] = text;
  m.texts["skill"] = name();
  m.numbers["track_id"] = track_id;
  sendTo("events", std::move(m));
}

void Skill::activate(const char* service, AgentMessage m) {
  m.type = msg::kActivate;
  m.sender = name();
  sendTo(service, std::move(m));
}

void Skill::deactivate(const char* service, double now) {
  sendTo(service, message(msg::kDeactivate, now));
}

void Skill::update(const char* service, AgentMessage m) {
  m.sender = name();
  sendTo(service, std::move(m));
}

void Skill::finish(SkillStatus s, const std::string& type, const std::string& text, double now) {
  {
    std::lock_guard lk(mu_);
    if (status_ != SkillStatus::Running) return;
    status_ = s;
    text_ = s == SkillStatus::Failed ? "failed: " + text : toString(s);
  }
  onHalted(now);
  event(type, name() + (text.empty() ? "" : ": " + text), now);
}

void Skill::succeed(const std::string& text, double now) {
  finish(SkillStatus::Succeeded, "SkillSucceeded", text, now);
}

void Skill::failWith(const std::string& why, double now) {
  finish(SkillStatus::Failed, "SkillFailed", why, now);
}

void Skill::handle(const AgentMessage& m) {
  if (m.type == msg::kPerception) {
    latest_ = m.perception;
    if (latest_ && status() == SkillStatus::Running) onPerception(*latest_);
  } else if (m.type == "Start") {
    auto args = validate(m.texts);
    if (!args) {
      event("SkillRefused", args.message(), m.stamp);
      return;
    }
    if (status() == SkillStatus::Running) onHalted(m.stamp);  // a restart with new arguments
    args_ = *args;
    starter_ = m.sender;
    {
      std::lock_guard lk(mu_);
      status_ = SkillStatus::Running;
      text_ = "running";
    }
    event("SkillStarted", name() + " started", m.stamp);
    onStart(args_, m.stamp);
  } else if (m.type == "Stop") {
    if (m.sender != starter_ && m.text("force") != "1") return;
    finish(SkillStatus::Halted, m.text("reason") == "preempted" ? "SkillPreempted" : "SkillStopped",
           m.text("reason"), m.stamp);
  } else {
    onOtherMessage(m);
  }
}

void Skill::tick(double now) {
  if (status() == SkillStatus::Running) onRunning(now);
}

}  // namespace heed::robot
