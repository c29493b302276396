#include "core/interest/interest_estimator.h"

#include <cmath>
#include <numbers>

#include "core/common/reuse.h"

namespace heed::core {
namespace {

constexpr const char* kInputs[] = {"Distance", "Angle", "Attention"};
constexpr const char* kOutput = "Interest";
constexpr const char* kApproach = "Approach";  // optional

}  // namespace

Status InterestEstimator::requirement(const fuzzy::Engine& e) {
  for (const char* n : kInputs) {
    if (e.inputIndex(n) < 0)
      return makeError(std::string("the interest rule base needs an input variable '") + n + "'");
  }
  if (e.outputIndex(kOutput) < 0)
    return makeError("the interest rule base needs an output variable 'Interest'");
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

// Per-thread scratch memory of an evaluation: sized on the first call, reused afterwards.
struct Scratch {
  fuzzy::Workspace ws;
  std::vector<double> inputs, outputs;
};

// Fills r in place (its trace keeps its strings' and vectors' buffers).
void evaluateInto(const fuzzy::Engine& e, Scratch& s, double x, double y, double attention,
                  double approach, InterestReport& r) {
  r.distance = std::hypot(x, y);
  r.angle_deg = std::atan2(y, x) * 180.0 / std::numbers::pi;
  r.attention_known = attention >= 0;
  r.attention = r.attention_known ? attention : InterestEstimator::neutralAttention(e);
  s.inputs.assign(e.inputCount(), std::nan(""));  // other inputs: no evidence
  s.inputs[e.inputIndex("Distance")] = r.distance;
  s.inputs[e.inputIndex("Angle")] = r.angle_deg;
  s.inputs[e.inputIndex("Attention")] = r.attention;
  r.approach = approach;
  if (const int a = e.inputIndex(kApproach); a >= 0) s.inputs[a] = approach;
  s.outputs.assign(e.outputCount(), 0.0);
  e.evaluate(s.inputs, s.outputs, s.ws, &r.trace);
  r.interest = s.outputs[e.outputIndex("Interest")];
}

}  // namespace

InterestReport InterestEstimator::evaluateOne(double x, double y, double attention,
                                              double approach) const {
  InterestReport r;
  evaluateOne(x, y, attention, r, approach);
  return r;
}

void InterestEstimator::evaluateOne(double x, double y, double attention, InterestReport& out,
                                    double approach) const {
  thread_local Scratch scratch;
  std::uint64_t version = 0;
  const auto engine = system_.snapshot(version);
  out.track_id = 0;
  evaluateInto(*engine, scratch, x, y, attention, approach, out);
  out.system_version = version;
}

void InterestEstimator::evaluate(std::vector<Track>& tracks,
                                 std::vector<InterestReport>& out) const {
  thread_local Scratch scratch;
  std::uint64_t version = 0;
  const auto engine = system_.snapshot(version);  // one engine for the whole frame
  for (Track& t : tracks) {
    if (t.state != TrackState::Confirmed) continue;
    InterestReport& r = out.emplace_back();
    evaluateInto(*engine, scratch, t.base.x(), t.base.y(), t.attention, t.approach, r);
    r.track_id = t.id;
    r.system_version = version;
    t.interest = r.interest;
  }
}

void InterestEstimator::evaluateFrame(std::vector<Track>& tracks, std::vector<InterestReport>& out,
                                      std::vector<InterestReport>* spare) const {
  thread_local Scratch scratch;
  std::uint64_t version = 0;
  const auto engine = system_.snapshot(version);  // one engine for the whole frame
  size_t n = 0;
  for (Track& t : tracks) {
    if (t.state != TrackState::Confirmed) continue;
    if (n == out.size()) {
      if (spare)
        resizeReusing(out, n + 1, *spare);  // a report kept from an earlier frame
      else
        out.emplace_back();
    }
    InterestReport& r = out[n++];
    evaluateInto(*engine, scratch, t.base.x(), t.base.y(), t.attention, t.approach, r);
    r.track_id = t.id;
    r.system_version = version;
    t.interest = r.interest;
  }
  if (spare)
    resizeReusing(out, n, *spare);  // fewer confirmed tracks: keep their buffers
  else
    out.resize(n);
}

}  // namespace heed::core
