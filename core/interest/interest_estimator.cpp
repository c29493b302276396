#include "core/interest/interest_estimator.h"

#include <cmath>
#include <numbers>

namespace heed::core {
namespace {

constexpr const char* kInputs[] = {"Distance", "Angle", "Attention"};
constexpr const char* kOutput = "Interest";

}  // namespace

std::string InterestEstimator::defaultPath() {
  return std::string(HEED_RESOURCES_DIR) + "/fuzzy/interest.fll";
}

Status InterestEstimator::requirement(const fuzzy::Engine& e) {
  for (const char* n : kInputs) {
    if (e.inputIndex(n) < 0) return makeError(std::string("the interest rule base needs an input variable '") + n + "'");
  }
  if (e.outputIndex(kOutput) < 0) return makeError("the interest rule base needs an output variable 'Interest'");
  return {};
}

double InterestEstimator::neutralAttention(const fuzzy::Engine& e) {
  const auto& v = e.spec().inputs[e.inputIndex("Attention")];
  for (const auto& t : v.terms) {
    if (t.name != "Medium") continue;
    if (const auto* tri = std::get_if<fuzzy::Triangle>(&t.shape)) return tri->b;
    if (const auto* tra = std::get_if<fuzzy::Trapezoid>(&t.shape)) return 0.5 * (tra->b + tra->c);
    if (const auto* g = std::get_if<fuzzy::Gaussian>(&t.shape)) return g->mean;
    if (const auto* b = std::get_if<fuzzy::Bell>(&t.shape)) return b->center;
  }
  return 0.5 * (v.minimum + v.maximum);
}

Result<InterestEstimator> InterestEstimator::fromText(const std::string& fll) {
  auto s = fuzzy::FuzzySystem::fromFll(fll, &InterestEstimator::requirement);
  if (!s) return s.error();
  return InterestEstimator(std::move(*s));
}

Result<InterestEstimator> InterestEstimator::fromFile(const std::string& path) {
  auto s = fuzzy::FuzzySystem::fromFile(path, &InterestEstimator::requirement);
  if (!s) return s.error();
  return InterestEstimator(std::move(*s));
}

namespace {

InterestReport evaluateWith(const fuzzy::Engine& e, fuzzy::Workspace& ws, double x, double y,
                            double attention) {
  InterestReport r;
  r.distance = std::hypot(x, y);
  r.angle_deg = std::atan2(y, x) * 180.0 / std::numbers::pi;
  r.attention_known = attention >= 0;
  r.attention = r.attention_known ? attention : InterestEstimator::neutralAttention(e);
  std::vector<double> inputs(e.inputCount(), std::nan(""));  // other inputs: no evidence
  inputs[e.inputIndex("Distance")] = r.distance;
  inputs[e.inputIndex("Angle")] = r.angle_deg;
  inputs[e.inputIndex("Attention")] = r.attention;
  std::vector<double> outputs(e.outputCount());
  e.evaluate(inputs, outputs, ws, &r.trace);
  r.interest = outputs[e.outputIndex("Interest")];
  return r;
}

}  // namespace

InterestReport InterestEstimator::evaluateOne(double x, double y, double attention) const {
  thread_local fuzzy::Workspace ws;
  const auto engine = system_.snapshot();
  return evaluateWith(*engine, ws, x, y, attention);
}

void InterestEstimator::evaluate(std::vector<Track>& tracks, std::vector<InterestReport>& out) const {
  thread_local fuzzy::Workspace ws;
  const auto engine = system_.snapshot();  // one engine for the whole frame
  for (Track& t : tracks) {
    if (t.state != TrackState::Confirmed) continue;
    InterestReport r = evaluateWith(*engine, ws, t.base.x(), t.base.y(), t.attention);
    r.track_id = t.id;
    t.interest = r.interest;
    out.push_back(std::move(r));
  }
}

}  // namespace heed::core
