#include "core/metrics/mot_challenge.h"

#include "core/io/bounded_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace heed::core {

namespace {

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size();
}

}  // namespace

Result<std::vector<MotChallengeRow>> parseMotChallenge(const std::string& text,
                                                       const std::string& source_name,
                                                       double min_confidence) {
  std::vector<MotChallengeRow> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream ls(line);
    std::vector<std::string> fields;
    for (std::string f; ls >> f;) fields.push_back(f);
    if (fields.empty()) continue;
    auto where = [&] { return source_name + ":" + std::to_string(line_no) + ": "; };
    if (fields.size() < 6)
      return makeError(where() +
                       "expected at least 6 fields (frame,id,bb_left,bb_top,"
                       "bb_width,bb_height), found " +
                       std::to_string(fields.size()));
    double v[7] = {0, 0, 0, 0, 0, 0, 1};
    const std::size_t n = std::min<std::size_t>(fields.size(), 7);
    for (std::size_t k = 0; k < n; ++k) {
      if (!parseDouble(fields[k], v[k]) || !std::isfinite(v[k]))
        return makeError(where() + "field " + std::to_string(k + 1) + " '" + fields[k] +
                         "' is not a number");
    }
    // Beyond ±2^53 a double holds no exact integer (and beyond long the cast is undefined).
    constexpr double kMaxInteger = 9007199254740992.0;
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || std::abs(v[0]) > kMaxInteger ||
        std::abs(v[1]) > kMaxInteger)
      return makeError(where() + "frame and id must be integers (|n| ≤ 2^53)");
    if (v[4] < 0 || v[5] < 0) return makeError(where() + "negative box width or height");
    if (v[6] < min_confidence) continue;
    MotChallengeRow r;
    r.frame = static_cast<long>(v[0]);
    r.id = static_cast<long>(v[1]);
    r.box = MotBox{v[2] - 1.0, v[3] - 1.0, v[4], v[5]};
    r.confidence = v[6];
    rows.push_back(r);
  }
  return rows;
}

Result<std::vector<MotChallengeRow>> readMotChallenge(const std::string& path,
                                                      double min_confidence) {
  // A sequence's file is megabytes; 256 MB holds the longest MOTChallenge sequence many times.
  auto text = readBoundedFile(path, 256u << 20, "MOTChallenge file");
  if (!text) return text.error();
  return parseMotChallenge(*text, path, min_confidence);
}

Result<MotAccumulator> evaluateMotChallenge(const std::vector<MotChallengeRow>& ground_truth,
                                            const std::vector<MotChallengeRow>& hypotheses,
                                            double max_iou_distance) {
  if (!(max_iou_distance >= 0 && max_iou_distance <= 1))
    return makeError("max IoU distance must be within [0, 1], got " +
                     std::to_string(max_iou_distance));
  std::map<long, std::vector<const MotChallengeRow*>> gt, hyp;
  std::set<long> frames;
  for (const auto& r : ground_truth) {
    gt[r.frame].push_back(&r);
    frames.insert(r.frame);
  }
  for (const auto& r : hypotheses) {
    hyp[r.frame].push_back(&r);
    frames.insert(r.frame);
  }
  MotAccumulator acc;
  std::vector<long> oids, hids;
  std::vector<MotBox> oboxes, hboxes;
  for (long frame : frames) {
    oids.clear();
    hids.clear();
    oboxes.clear();
    hboxes.clear();
    if (auto it = gt.find(frame); it != gt.end())
      for (const auto* r : it->second) {
        oids.push_back(r->id);
        oboxes.push_back(r->box);
      }
    if (auto it = hyp.find(frame); it != hyp.end())
      for (const auto* r : it->second) {
        hids.push_back(r->id);
        hboxes.push_back(r->box);
      }
    Status s = acc.update(frame, oids, hids, iouDistanceMatrix(oboxes, hboxes, max_iou_distance));
    if (!s) return s.error();
  }
  return acc;
}

}  // namespace heed::core
