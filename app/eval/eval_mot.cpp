// heed-eval mot GT.txt TEST.txt [GT2.txt TEST2.txt ...] [--json] [--max-distance D]
// Scores MOTChallenge tracker output against ground truth with CLEAR-MOT and identity
// metrics, as py-motmetrics' compare_to_groundtruth(gt, test, 'iou', distth=D) does.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/common/command_registry.h"
#include "core/metrics/mot_challenge.h"
#include "core/metrics/mot_metrics.h"

namespace {

using heed::core::MotMetrics;

const char* kUsage =
    "usage: heed-eval mot GT.txt TEST.txt [GT2.txt TEST2.txt ...] [--json] [--max-distance D]\n"
    "  Scores MOTChallenge files (frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z).\n"
    "  Matching: d = 1 - IoU, pairs with d > D (default 0.5) are never matched.\n"
    "  MOTP is the mean of 1 - IoU over the matches (lower is better; the MOTChallenge\n"
    "  devkit prints (1 - MOTP) * 100). Several GT/TEST pairs add an OVERALL row.\n";

std::string sequenceName(const std::string& gt_path) {
  std::filesystem::path p(gt_path);
  std::string parent = p.parent_path().filename().string();
  return parent.empty() ? p.stem().string() : parent;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string metricsJson(const MotMetrics& m, const std::string& indent) {
  std::string out;
  const auto fields = heed::core::motMetricsFields(m);
  for (std::size_t i = 0; i < fields.size(); ++i)
    out += indent + jsonString(fields[i].first) + ": " + jsonNumber(fields[i].second) +
           (i + 1 < fields.size() ? ",\n" : "\n");
  return out;
}

void printTable(const std::vector<std::string>& names, const std::vector<MotMetrics>& rows) {
  std::printf("%-16s %6s %6s %6s %6s %6s %4s %4s %4s %4s %6s %6s %4s %4s %7s %6s\n", "",
              "IDF1", "IDP", "IDR", "Rcll", "Prcn", "GT", "MT", "PT", "ML", "FP", "FN", "IDs",
              "FM", "MOTA", "MOTP");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const MotMetrics& m = rows[i];
    std::printf("%-16s %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %4ld %4ld %4ld %4ld %6ld %6ld %4ld "
                "%4ld %6.1f%% %6.3f\n",
                names[i].c_str(), 100 * m.idf1, 100 * m.idp, 100 * m.idr, 100 * m.recall,
                100 * m.precision, m.num_unique_objects, m.mostly_tracked, m.partially_tracked,
                m.mostly_lost, m.num_false_positives, m.num_misses, m.num_switches,
                m.num_fragmentations, 100 * m.mota, m.motp);
  }
  std::printf("(MOTP = mean 1 - IoU of the matches, lower is better; %d frames in total)\n",
              [&] {
                long n = 0;
                for (std::size_t i = 0; i < rows.size(); ++i)
                  if (names[i] != "OVERALL") n += rows[i].num_frames;
                return static_cast<int>(n);
              }());
}

int runMot(const std::vector<std::string>& args) {
  bool json = false;
  double max_distance = 0.5;
  std::vector<std::string> files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--max-distance") {
      if (i + 1 >= args.size()) {
        std::cerr << "heed-eval mot: --max-distance needs a value\n" << kUsage;
        return 2;
      }
      char* end = nullptr;
      max_distance = std::strtod(args[++i].c_str(), &end);
      if (end == args[i].c_str() || *end != '\0' || !(max_distance >= 0 && max_distance <= 1)) {
        std::cerr << "heed-eval mot: --max-distance needs a number in [0, 1], got '" << args[i]
                  << "'\n";
        return 2;
      }
    } else if (a.size() > 1 && a[0] == '-') {
      std::cerr << "heed-eval mot: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty() || files.size() % 2 != 0) {
    std::cerr << "heed-eval mot: give ground-truth and test files in pairs (got "
              << files.size() << " file" << (files.size() == 1 ? "" : "s") << ")\n"
              << kUsage;
    return 2;
  }

  std::vector<std::string> names;
  std::vector<MotMetrics> rows;
  for (std::size_t k = 0; k < files.size(); k += 2) {
    auto gt = heed::core::readMotChallenge(files[k]);
    if (!gt) { std::cerr << "heed-eval mot: " << gt.message() << "\n"; return 1; }
    auto test = heed::core::readMotChallenge(files[k + 1]);
    if (!test) { std::cerr << "heed-eval mot: " << test.message() << "\n"; return 1; }
    auto acc = heed::core::evaluateMotChallenge(*gt, *test, max_distance);
    if (!acc) { std::cerr << "heed-eval mot: " << acc.message() << "\n"; return 1; }
    names.push_back(sequenceName(files[k]));
    rows.push_back(acc->computeMetrics());
  }
  const MotMetrics overall = heed::core::combineMotMetrics(rows);

  if (json) {
    std::string out = "{\n  \"protocol\": {\"distance\": \"1 - IoU\", \"max_distance\": " +
                      jsonNumber(max_distance) + "},\n  \"sequences\": [\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      out += "    {\n      \"name\": " + jsonString(names[i]) + ",\n      \"gt\": " +
             jsonString(files[2 * i]) + ",\n      \"test\": " + jsonString(files[2 * i + 1]) +
             ",\n" + metricsJson(rows[i], "      ") + "    }" +
             (i + 1 < rows.size() ? ",\n" : "\n");
    }
    out += "  ],\n  \"overall\": {\n" + metricsJson(overall, "    ") + "  }\n}\n";
    std::cout << out;
  } else {
    if (rows.size() > 1) {
      names.push_back("OVERALL");
      rows.push_back(overall);
    }
    printTable(names, rows);
  }
  return 0;
}

}  // namespace

HEED_COMMAND("mot", "score MOTChallenge tracker output (CLEAR-MOT, IDF1) like py-motmetrics",
             runMot);
