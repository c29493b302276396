#include "net/codec/perception_codec.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <opencv2/imgcodecs.hpp>

#include "heed/v1/perception.pb.h"
#include "net/detail/pb_common.h"
#include "net/detail/zstd_util.h"

namespace heed::net {

using detail::fromPb;
using detail::toPb;

namespace {

constexpr long kMaxCells = 4096L * 4096L;
constexpr int kMaxBins = 65536;

Eigen::Vector2d vec(const heed::v1::Vec2& v) { return {v.x(), v.y()}; }

void toPb(const core::ColorModel& c, heed::v1::ColorHistogram* out) {
  out->mutable_bins()->Add(c.bins.begin(), c.bins.end());
}
core::ColorModel fromPbColor(const heed::v1::ColorHistogram& h) {
  core::ColorModel c;
  c.bins.assign(h.bins().begin(), h.bins().end());
  return c;
}

heed::v1::Track::State toPb(core::TrackState s) {
  switch (s) {
    case core::TrackState::Tentative:
      return heed::v1::Track::TENTATIVE;
    case core::TrackState::Confirmed:
      return heed::v1::Track::CONFIRMED;
    case core::TrackState::Lost:
      return heed::v1::Track::LOST;
  }
  return heed::v1::Track::STATE_UNSPECIFIED;
}

heed::v1::TrackEvent::Type toPb(core::TrackEventType t) {
  switch (t) {
    case core::TrackEventType::PersonDetected:
      return heed::v1::TrackEvent::PERSON_DETECTED;
    case core::TrackEventType::PersonTracked:
      return heed::v1::TrackEvent::PERSON_TRACKED;
    case core::TrackEventType::PersonLost:
      return heed::v1::TrackEvent::PERSON_LOST;
  }
  return heed::v1::TrackEvent::TYPE_UNSPECIFIED;
}

void toPb(const std::vector<core::fuzzy::TermDegree>& in,
          google::protobuf::RepeatedPtrField<heed::v1::TermDegree>* out) {
  for (const auto& t : in) {
    auto* d = out->Add();
    d->set_term(t.term);
    d->set_degree(t.degree);
  }
}
std::vector<core::fuzzy::TermDegree> fromPb(
    const google::protobuf::RepeatedPtrField<heed::v1::TermDegree>& in) {
  std::vector<core::fuzzy::TermDegree> out;
  out.reserve(in.size());
  for (const auto& t : in) out.push_back({t.term(), t.degree()});
  return out;
}

void toPb(const core::fuzzy::FuzzyTrace& t, heed::v1::FuzzyTrace* out) {
  for (const auto& i : t.inputs) {
    auto* p = out->add_inputs();
    p->set_variable(i.variable);
    p->set_value(i.value);
    p->set_in_range(i.in_range);
    toPb(i.terms, p->mutable_terms());
  }
  for (const auto& r : t.rules) {
    auto* p = out->add_rules();
    p->set_text(r.text);
    p->set_firing(r.firing);
  }
  for (const auto& o : t.outputs) {
    auto* p = out->add_outputs();
    p->set_variable(o.variable);
    p->set_minimum(o.minimum);
    p->set_maximum(o.maximum);
    p->set_crisp(o.crisp);
    toPb(o.clipped, p->mutable_clipped());
    p->mutable_aggregated()->Add(o.aggregated.begin(), o.aggregated.end());
  }
}

core::fuzzy::FuzzyTrace fromPb(const heed::v1::FuzzyTrace& t) {
  core::fuzzy::FuzzyTrace out;
  for (const auto& i : t.inputs()) {
    core::fuzzy::InputTrace it;
    it.variable = i.variable();
    it.value = i.value();
    it.in_range = i.in_range();
    it.terms = fromPb(i.terms());
    out.inputs.push_back(std::move(it));
  }
  for (const auto& r : t.rules()) out.rules.push_back({r.text(), r.firing()});
  for (const auto& o : t.outputs()) {
    core::fuzzy::OutputTrace ot;
    ot.variable = o.variable();
    ot.minimum = o.minimum();
    ot.maximum = o.maximum();
    ot.crisp = o.crisp();
    ot.clipped = fromPb(o.clipped());
    ot.aggregated.assign(o.aggregated().begin(), o.aggregated().end());
    out.outputs.push_back(std::move(ot));
  }
  return out;
}

void encodeGrid(const cv::Mat& m, const MapCodecOptions& o, heed::v1::QuantizedGrid* out) {
  out->set_bits(static_cast<unsigned>(o.bits));
  if (m.empty()) return;
  cv::Mat f;
  if (m.type() == CV_32FC1)
    f = m;
  else
    m.convertTo(f, CV_32F);
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (int r = 0; r < f.rows; ++r) {
    const float* p = f.ptr<float>(r);
    for (int c = 0; c < f.cols; ++c)
      if (std::isfinite(p[c])) {
        lo = std::min(lo, p[c]);
        hi = std::max(hi, p[c]);
      }
  }
  if (lo > hi) lo = hi = 0;
  const unsigned nan_code = (1u << o.bits) - 1;
  const float scale = hi > lo ? (hi - lo) / static_cast<float>(nan_code - 1) : 1.0f;
  out->set_scale(scale);
  out->set_offset(lo);
  out->set_rows(f.rows);
  out->set_cols(f.cols);
  const int bytes = o.bits / 8;
  std::string raw(static_cast<std::size_t>(f.rows) * f.cols * bytes, '\0');
  auto* dst = reinterpret_cast<unsigned char*>(raw.data());
  const float inv = 1.0f / scale;
  for (int r = 0; r < f.rows; ++r) {
    const float* p = f.ptr<float>(r);
    for (int c = 0; c < f.cols; ++c, dst += bytes) {
      unsigned q = nan_code;
      if (std::isfinite(p[c])) {
        const float v = std::round((p[c] - lo) * inv);
        q = static_cast<unsigned>(std::clamp(v, 0.0f, static_cast<float>(nan_code - 1)));
      }
      dst[0] = static_cast<unsigned char>(q & 0xff);  // little-endian on the wire
      if (bytes == 2) dst[1] = static_cast<unsigned char>(q >> 8);
    }
  }
  if (o.zstd_level > 0) {
    out->set_zstd(true);
    out->set_data(detail::zstdCompress(raw, o.zstd_level));
  } else {
    out->set_data(std::move(raw));
  }
}

core::Result<cv::Mat> decodeGrid(const heed::v1::QuantizedGrid& g, const char* what) {
  const std::string w = std::string("PlanViewMaps ") + what;
  if (g.rows() == 0 && g.cols() == 0) return cv::Mat();
  if (g.rows() <= 0 || g.cols() <= 0 || static_cast<long>(g.rows()) * g.cols() > kMaxCells)
    return core::makeError(w + ": grid size " + std::to_string(g.rows()) + "x" +
                           std::to_string(g.cols()) + " is out of range");
  if (g.bits() != 8 && g.bits() != 16)
    return core::makeError(w + ": " + std::to_string(g.bits()) + " bits per cell (8 or 16)");
  const int bytes = static_cast<int>(g.bits()) / 8;
  const std::size_t n = static_cast<std::size_t>(g.rows()) * g.cols() * bytes;
  std::string raw;
  if (g.zstd()) {
    auto st = detail::zstdDecompressExact(g.data(), n, raw);
    if (!st) return core::makeError(w + ": " + st.message());
  } else {
    raw = g.data();
  }
  if (raw.size() != n)
    return core::makeError(w + ": " + std::to_string(raw.size()) + " bytes of cells, expected " +
                           std::to_string(n));
  const unsigned nan_code = (1u << g.bits()) - 1;
  cv::Mat m(g.rows(), g.cols(), CV_32FC1);
  const auto* src = reinterpret_cast<const unsigned char*>(raw.data());
  for (int r = 0; r < m.rows; ++r) {
    float* p = m.ptr<float>(r);
    for (int c = 0; c < m.cols; ++c, src += bytes) {
      const unsigned q = bytes == 2 ? (src[0] | (src[1] << 8)) : src[0];
      p[c] = q == nan_code ? std::numeric_limits<float>::quiet_NaN()
                           : g.offset() + g.scale() * static_cast<float>(q);
    }
  }
  return m;
}

}  // namespace

std::string encodePerception(const core::PerceptionResult& r) {
  heed::v1::Perception m;
  detail::fillHeader(m.mutable_header(), r.stamp, r.frame, "odom");
  for (const auto& c : r.candidates) {
    auto* p = m.add_candidates();
    detail::set(p->mutable_base(), c.base.x(), c.base.y());
    detail::set(p->mutable_odom(), c.odom.x(), c.odom.y());
    p->set_occupancy_region(c.occupancy_region);
    p->set_height_region(c.height_region);
    p->set_likelihood(c.likelihood);
    p->set_distance(c.distance);
    toPb(c.bbox, p->mutable_bbox());
    toPb(c.color, p->mutable_color());
    toPb(c.head_roi, p->mutable_head_roi());
    p->set_face(c.face);
    toPb(c.face_rect, p->mutable_face_rect());
  }
  for (const auto& t : r.tracks) {
    auto* p = m.add_tracks();
    p->set_id(t.id);
    p->set_state(toPb(t.state));
    detail::set(p->mutable_position(), t.x[0], t.x[1]);
    detail::set(p->mutable_velocity(), t.x[2], t.x[3]);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) p->add_covariance(t.P(i, j));
    detail::set(p->mutable_base(), t.base.x(), t.base.y());
    toPb(t.color, p->mutable_color());
    p->set_matched(t.matched);
    p->set_face_seen(t.face_seen);
    p->set_face_this_frame(t.face_this_frame);
    p->set_first_seen(t.first_seen);
    p->set_last_seen(t.last_seen);
    p->set_candidate_index(t.candidate_index);
    p->set_height(t.height);
    toPb(t.bbox, p->mutable_bbox());
    toPb(t.head_roi, p->mutable_head_roi());
    p->set_attention(t.attention);
    p->set_interest(t.interest);
  }
  for (const auto& e : r.events) {
    auto* p = m.add_events();
    p->set_type(toPb(e.type));
    p->set_track_id(e.track_id);
    p->set_stamp(e.stamp);
    detail::set(p->mutable_position(), e.position.x(), e.position.y());
    detail::set(p->mutable_predicted(), e.predicted.x(), e.predicted.y());
    p->set_sigma(e.sigma);
    p->set_matched(e.matched);
  }
  for (const auto& i : r.interest) {
    auto* p = m.add_interest();
    p->set_track_id(i.track_id);
    p->set_distance(i.distance);
    p->set_angle_deg(i.angle_deg);
    p->set_attention(i.attention);
    p->set_attention_known(i.attention_known);
    p->set_approach(i.approach);
    p->set_interest(i.interest);
    p->set_system_version(i.system_version);
    toPb(i.trace, p->mutable_trace());
  }
  auto* t = m.mutable_timings();
  t->set_stereo(r.timings.stereo);
  t->set_projection(r.timings.projection);
  t->set_candidates(r.timings.candidates);
  t->set_faces(r.timings.faces);
  t->set_tracking(r.timings.tracking);
  t->set_attention(r.timings.attention);
  t->set_total(r.timings.total);
  if (r.background_frames >= 0) {
    m.mutable_background()->set_registered_frames(r.background_frames);
    m.mutable_background()->set_registering(r.background_registering);
  }
  return m.SerializeAsString();
}

namespace {

using detail::fromPb;  // beside this file's own overloads (the Rect one)

core::Result<core::PersonCandidate> candidateFromPb(const heed::v1::PersonCandidate& p) {
  if (p.color().bins_size() > kMaxBins)
    return core::makeError("Perception: candidate colour histogram has too many bins");
  core::PersonCandidate c;
  c.base = vec(p.base());
  c.odom = vec(p.odom());
  c.occupancy_region = p.occupancy_region();
  c.height_region = p.height_region();
  c.likelihood = p.likelihood();
  c.distance = p.distance();
  c.bbox = fromPb(p.bbox());
  c.color = fromPbColor(p.color());
  c.head_roi = fromPb(p.head_roi());
  c.face = p.face();
  c.face_rect = fromPb(p.face_rect());
  return c;
}

core::Result<core::Track> trackFromPb(const heed::v1::Track& p) {
  if (p.covariance_size() != 16 && p.covariance_size() != 0)
    return core::makeError("Perception: track " + std::to_string(p.id()) + " has " +
                           std::to_string(p.covariance_size()) +
                           " covariance entries, expected 16 (4x4)");
  core::Track t;
  t.id = p.id();
  switch (p.state()) {
    case heed::v1::Track::TENTATIVE:
      t.state = core::TrackState::Tentative;
      break;
    case heed::v1::Track::CONFIRMED:
      t.state = core::TrackState::Confirmed;
      break;
    case heed::v1::Track::LOST:
      t.state = core::TrackState::Lost;
      break;
    default:
      return core::makeError("Perception: track " + std::to_string(p.id()) +
                             " has an unknown state");
  }
  t.x = {p.position().x(), p.position().y(), p.velocity().x(), p.velocity().y()};
  if (p.covariance_size() == 16)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) t.P(i, j) = p.covariance(i * 4 + j);
  t.base = vec(p.base());
  t.color = fromPbColor(p.color());
  t.matched = p.matched();
  t.face_seen = p.face_seen();
  t.face_this_frame = p.face_this_frame();
  t.first_seen = p.first_seen();
  t.last_seen = p.last_seen();
  t.candidate_index = p.candidate_index();
  t.height = p.height();
  t.bbox = fromPb(p.bbox());
  t.head_roi = fromPb(p.head_roi());
  t.attention = p.attention();
  t.interest = p.interest();
  return t;
}

core::Result<core::TrackEvent> eventFromPb(const heed::v1::TrackEvent& p) {
  core::TrackEvent e;
  switch (p.type()) {
    case heed::v1::TrackEvent::PERSON_DETECTED:
      e.type = core::TrackEventType::PersonDetected;
      break;
    case heed::v1::TrackEvent::PERSON_TRACKED:
      e.type = core::TrackEventType::PersonTracked;
      break;
    case heed::v1::TrackEvent::PERSON_LOST:
      e.type = core::TrackEventType::PersonLost;
      break;
    default:
      return core::makeError("Perception: track event of unknown type");
  }
  e.track_id = p.track_id();
  e.stamp = p.stamp();
  e.position = vec(p.position());
  e.predicted = vec(p.predicted());
  e.sigma = p.sigma();
  e.matched = p.matched();
  return e;
}

core::InterestReport interestFromPb(const heed::v1::InterestReport& p) {
  core::InterestReport i;
  i.track_id = p.track_id();
  i.distance = p.distance();
  i.angle_deg = p.angle_deg();
  i.attention = p.attention();
  i.attention_known = p.attention_known();
  i.approach = p.approach();
  i.interest = p.interest();
  i.system_version = p.system_version();
  i.trace = fromPb(p.trace());
  return i;
}

}  // namespace

core::Result<core::PerceptionResult> decodePerception(std::string_view bytes) {
  heed::v1::Perception m;
  if (auto st = detail::parse(m, bytes, "Perception"); !st) return st.error();
  core::PerceptionResult r;
  r.frame = static_cast<long>(m.header().frame());
  r.stamp = m.header().stamp();
  for (const auto& p : m.candidates()) {
    auto c = candidateFromPb(p);
    if (!c) return c.error();
    r.candidates.push_back(std::move(*c));
  }
  for (const auto& p : m.tracks()) {
    auto t = trackFromPb(p);
    if (!t) return t.error();
    r.tracks.push_back(std::move(*t));
  }
  for (const auto& p : m.events()) {
    auto e = eventFromPb(p);
    if (!e) return e.error();
    r.events.push_back(*e);
  }
  for (const auto& p : m.interest()) r.interest.push_back(interestFromPb(p));
  const auto& t = m.timings();
  r.timings = {t.stereo(),   t.projection(), t.candidates(), t.faces(),
               t.tracking(), t.attention(),  t.total()};
  if (m.has_background()) {
    if (m.background().registered_frames() < 0)
      return core::makeError("perception: background.registered_frames is negative (" +
                             std::to_string(m.background().registered_frames()) + ")");
    r.background_frames = m.background().registered_frames();
    r.background_registering = m.background().registering();
  }
  return r;
}

core::Status MapCodecOptions::validate() const {
  if (bits != 8 && bits != 16)
    return core::makeError("map quantisation must be 8 or 16 bits, got " + std::to_string(bits));
  if (zstd_level < 0 || zstd_level > 19)
    return core::makeError("map zstd level must be in 0..19, got " + std::to_string(zstd_level));
  return {};
}

std::string encodePlanViewMaps(const core::PlanViewMaps& maps, double stamp, long frame,
                               const MapCodecOptions& options) {
  MapCodecOptions o = options;
  if (!o.validate()) o = MapCodecOptions{};
  heed::v1::PlanViewMaps m;
  detail::fillHeader(m.mutable_header(), stamp, frame, "map");
  auto* g = m.mutable_grid();
  g->set_cell(maps.grid.cell);
  g->set_x_min(maps.grid.x_min);
  g->set_x_max(maps.grid.x_max);
  g->set_y_min(maps.grid.y_min);
  g->set_y_max(maps.grid.y_max);
  g->set_yaw(maps.grid.yaw);
  const cv::Mat& any = !maps.occupancy.empty() ? maps.occupancy
                       : !maps.height.empty()  ? maps.height
                                               : maps.likelihood;
  g->set_rows(any.rows);
  g->set_cols(any.cols);
  encodeGrid(maps.occupancy, o, m.mutable_occupancy());
  encodeGrid(maps.height, o, m.mutable_height());
  encodeGrid(maps.likelihood, o, m.mutable_likelihood());
  return m.SerializeAsString();
}

core::Result<core::PlanViewMaps> decodePlanViewMaps(std::string_view bytes) {
  heed::v1::PlanViewMaps m;
  if (auto st = detail::parse(m, bytes, "PlanViewMaps"); !st) return st.error();
  core::PlanViewMaps out;
  const auto& g = m.grid();
  if (!(std::isfinite(g.cell()) && g.cell() >= 0))
    return core::makeError("PlanViewMaps: cell size must be a positive number");
  out.grid.cell = g.cell();
  out.grid.x_min = g.x_min();
  out.grid.x_max = g.x_max();
  out.grid.y_min = g.y_min();
  out.grid.y_max = g.y_max();
  out.grid.yaw = g.yaw();
  auto o = decodeGrid(m.occupancy(), "occupancy");
  if (!o) return o.error();
  auto h = decodeGrid(m.height(), "height");
  if (!h) return h.error();
  auto l = decodeGrid(m.likelihood(), "likelihood");
  if (!l) return l.error();
  out.occupancy = *o;
  out.height = *h;
  out.likelihood = *l;
  return out;
}

std::string encodeFaceCrops(const std::vector<core::FaceCrop>& faces, double stamp, long frame,
                            int jpeg_quality) {
  heed::v1::FaceCrops m;
  detail::fillHeader(m.mutable_header(), stamp, frame, "camera");
  for (const auto& f : faces) {
    auto* p = m.add_crops();
    p->set_track_id(f.track_id);
    p->set_candidate_index(f.candidate_index);
    toPb(f.rect, p->mutable_rect());
    if (!f.bgr.empty()) {
      std::vector<uchar> buf;
      if (cv::imencode(".jpg", f.bgr, buf,
                       {cv::IMWRITE_JPEG_QUALITY, std::clamp(jpeg_quality, 1, 100)}))
        p->set_jpeg(reinterpret_cast<const char*>(buf.data()), buf.size());
    }
  }
  return m.SerializeAsString();
}

core::Result<std::vector<core::FaceCrop>> decodeFaceCrops(std::string_view bytes) {
  heed::v1::FaceCrops m;
  if (auto st = detail::parse(m, bytes, "FaceCrops"); !st) return st.error();
  std::vector<core::FaceCrop> out;
  for (const auto& p : m.crops()) {
    core::FaceCrop f;
    f.track_id = p.track_id();
    f.candidate_index = p.candidate_index();
    f.rect = fromPb(p.rect());
    if (!p.jpeg().empty()) {
      f.bgr = detail::safeImdecode(p.jpeg(), cv::IMREAD_COLOR, 0, 0, 2048);
      if (f.bgr.empty())
        return core::makeError("FaceCrops: the crop of track " + std::to_string(f.track_id) +
                               " is not a decodable JPEG");
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace heed::net
