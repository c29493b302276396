// heed-eval mot GT.txt TEST.txt [GT2.txt TEST2.txt ...] [--json] [--max-distance D]
// Scores MOTChallenge tracker output against ground truth with CLEAR-MOT and identity
// metrics, as py-motmetrics' compare_to_groundtruth(gt, test, 'iou', distth=D) does.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/json_output.h"
#include "core/metrics/mot_challenge.h"
#include "core/metrics/mot_metrics.h"

namespace {

using heed::app::Json;
using heed::core::MotMetrics;

std::string sequenceName(const std::string& gt_path) {
  std::filesystem::path p(gt_path);
  std::string parent = p.parent_path().filename().string();
  return parent.empty() ? p.stem().string() : parent;
}

Json metricsJson(const MotMetrics& m) {
  Json o = Json::object();
  for (const auto& [name, value] : heed::core::motMetricsFields(m)) o[name] = value;
  return o;
}

void printTable(const std::vector<std::string>& names, const std::vector<MotMetrics>& rows) {
  std::printf("%-16s %6s %6s %6s %6s %6s %4s %4s %4s %4s %6s %6s %4s %4s %7s %6s\n", "", "IDF1",
              "IDP", "IDR", "Rcll", "Prcn", "GT", "MT", "PT", "ML", "FP", "FN", "IDs", "FM", "MOTA",
              "MOTP");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const MotMetrics& m = rows[i];
    std::printf(
        "%-16s %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %4ld %4ld %4ld %4ld %6ld %6ld %4ld "
        "%4ld %6.1f%% %6.3f\n",
        names[i].c_str(), 100 * m.idf1, 100 * m.idp, 100 * m.idr, 100 * m.recall, 100 * m.precision,
        m.num_unique_objects, m.mostly_tracked, m.partially_tracked, m.mostly_lost,
        m.num_false_positives, m.num_misses, m.num_switches, m.num_fragmentations, 100 * m.mota,
        m.motp);
  }
  std::printf("(MOTP = mean 1 - IoU of the matches, lower is better; %d frames in total)\n", [&] {
    long n = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (names[i] != "OVERALL") n += rows[i].num_frames;
    return static_cast<int>(n);
  }());
}

struct MotCommand {
  std::vector<std::string> files;
  double max_distance = 0.5;
  bool json = false;
};

Json motJson(const MotCommand& c, const std::vector<std::string>& names,
             const std::vector<MotMetrics>& rows, const MotMetrics& overall) {
  Json sequences = Json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Json s = {{"name", names[i]}, {"gt", c.files[2 * i]}, {"test", c.files[2 * i + 1]}};
    s.update(metricsJson(rows[i]));
    sequences.push_back(std::move(s));
  }
  return {{"protocol", {{"distance", "1 - IoU"}, {"max_distance", c.max_distance}}},
          {"sequences", std::move(sequences)},
          {"overall", metricsJson(overall)}};
}

int runMot(const MotCommand& c) {
  if (c.files.empty() || c.files.size() % 2 != 0) {
    std::cerr << "heed-eval mot: give ground-truth and test files in pairs (got " << c.files.size()
              << " file" << (c.files.size() == 1 ? "" : "s") << "; see --help)\n";
    return 2;
  }
  std::vector<std::string> names;
  std::vector<MotMetrics> rows;
  for (std::size_t k = 0; k < c.files.size(); k += 2) {
    auto gt = heed::core::readMotChallenge(c.files[k]);
    if (!gt) {
      std::cerr << "heed-eval mot: " << gt.message() << "\n";
      return 1;
    }
    auto test = heed::core::readMotChallenge(c.files[k + 1]);
    if (!test) {
      std::cerr << "heed-eval mot: " << test.message() << "\n";
      return 1;
    }
    auto acc = heed::core::evaluateMotChallenge(*gt, *test, c.max_distance);
    if (!acc) {
      std::cerr << "heed-eval mot: " << acc.message() << "\n";
      return 1;
    }
    names.push_back(sequenceName(c.files[k]));
    rows.push_back(acc->computeMetrics());
  }
  const MotMetrics overall = heed::core::combineMotMetrics(rows);
  if (c.json) {
    heed::app::printJson(std::cout, motJson(c, names, rows, overall));
    return 0;
  }
  if (rows.size() > 1) {
    names.push_back("OVERALL");
    rows.push_back(overall);
  }
  printTable(names, rows);
  return 0;
}

heed::app::CommandAction defineMot(CLI::App& cmd) {
  auto c = std::make_shared<MotCommand>();
  cmd.add_option("files", c->files,
                 "ground-truth and test files in pairs: GT.txt TEST.txt [GT2.txt TEST2.txt ...]");
  cmd.add_option("--max-distance", c->max_distance,
                 "pairs with d = 1 - IoU above this are never matched")
      ->check(heed::app::inRange(0, 1));
  cmd.add_flag("--json", c->json, "print JSON instead of the table");
  cmd.footer(
      "Scores MOTChallenge files (frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z).\n"
      "MOTP is the mean of 1 - IoU over the matches (lower is better; the MOTChallenge devkit\n"
      "prints (1 - MOTP) * 100). Several GT/TEST pairs add an OVERALL row.");
  return [c] { return runMot(*c); };
}

}  // namespace

HEED_COMMAND("mot", "score MOTChallenge tracker output (CLEAR-MOT, IDF1) like py-motmetrics",
             defineMot);
