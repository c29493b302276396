// The writer's bytes for a fixed input (tests/net/data/writer_golden.mcap, made by the
// writer of an earlier version) and what the reader finds in them.
#include <QtTest>

#include <fstream>
#include <iterator>

#include "mcap_golden.h"
#include "net/mcap/mcap_reader.h"

using namespace heed;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}
std::string goldenPath() {
  return std::string(HEED_SOURCE_DIR) + "/tests/net/data/writer_golden.mcap";
}
}  // namespace

class TestMcapGolden : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* n) { return (dir_.path() + "/" + n).toStdString(); }

 private slots:
  // The writer's output for a fixed input is what it was when the golden file was made: a
  // file written by one version reads the same in the next, and tools that compare
  // recordings by hash keep working.
  void writer_fixedInput_writesTheGoldenBytes() {
    const auto p = path("golden.mcap");
    auto st = net::testing::writeGolden(p);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    const std::string got = slurp(p);
    const std::string want = slurp(goldenPath());
    QVERIFY(!want.empty());
    std::size_t first = 0;
    while (first < std::min(got.size(), want.size()) && got[first] == want[first]) ++first;
    QVERIFY2(got == want, qPrintable(QString("sizes %1 / %2, first difference at byte %3")
                                         .arg(got.size())
                                         .arg(want.size())
                                         .arg(first)));
  }

  void goldenFile_readsBack_everyRecordKindItHolds() {
    auto r = net::McapReader::open(goldenPath());
    QVERIFY(r.ok());
    net::McapReader& m = **r;
    QVERIFY(m.hasSummary());
    QVERIFY(m.warnings().empty());
    QCOMPARE(m.library(), std::string("heed-golden"));
    QCOMPARE(m.messageCount(), std::uint64_t(43));
    QCOMPARE(m.startTime(), std::uint64_t(500));
    QCOMPARE(m.endTime(), std::uint64_t(3'000'000'000));
    QCOMPARE(m.channels().size(), std::size_t(3));
    QCOMPARE(m.channelByTopic("/tracks")->metadata.at("frame"), std::string("odom"));
    QCOMPARE(m.channelByTopic("/log")->schema_encoding, std::string("jsonschema"));
    QCOMPARE(m.channelByTopic("/raw")->schema_id, std::uint16_t(0));
    QCOMPARE(m.metadata().size(), std::size_t(2));
    QCOMPARE(m.metadata().at("run").at("seed"), std::string("7"));
    std::size_t n = 0;
    std::uint64_t last = 0;
    while (auto msg = m.next()) {
      QVERIFY(msg->log_time >= last);
      last = msg->log_time;
      ++n;
    }
    QCOMPARE(n, std::size_t(43));
  }
};

QTEST_APPLESS_MAIN(TestMcapGolden)
#include "tst_mcap_golden.moc"
