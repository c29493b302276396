// MCAP writer and reader: summary, message order, seek through the indexes, files cut off
// while recording, and damaged chunks reported with their offset and skipped.
#include <QtTest>

#include <fstream>
#include <iterator>

#include "net/mcap/mcap_reader.h"
#include "net/mcap/mcap_writer.h"

using namespace heed;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}
void spit(const std::string& p, const std::string& d) {
  std::ofstream(p, std::ios::binary).write(d.data(), static_cast<std::streamsize>(d.size()));
}
std::string payload(int i) {
  return "message-" + std::to_string(i) + std::string(200, char('a' + i % 26));
}

// 3 channels, 60 messages, 10 ms apart; a chunk closed every 10 messages. Returns the file
// size after each chunk.
std::vector<std::uint64_t> writeSample(const std::string& path, int zstd_level) {
  net::McapWriterOptions o;
  o.zstd_level = zstd_level;
  o.chunk_size = 1 << 20;
  auto w = net::McapWriter::open(path, o);
  if (!w) qFatal("%s", w.message().c_str());
  const auto s = (*w)->addSchema("test.Text", "jsonschema", "{}");
  const std::uint16_t ch[3] = {(*w)->addChannel(s, "a", "json"), (*w)->addChannel(s, "b", "json"),
                               (*w)->addChannel(0, "c", "raw", {{"k", "v"}})};
  std::vector<std::uint64_t> ends;
  (void)(*w)->writeMetadata("run", {{"scenario", "interest"}});
  for (int i = 0; i < 60; ++i) {
    auto st = (*w)->write(ch[i % 3], 1'000'000'000ull + i * 10'000'000ull, payload(i));
    if (!st) qFatal("%s", st.message().c_str());
    if (i % 10 == 9) {
      (void)(*w)->flush();
      ends.push_back((*w)->stats().file_bytes);
    }
  }
  if (auto st = (*w)->close(); !st) qFatal("%s", st.message().c_str());
  return ends;
}
}  // namespace

class TestMcap : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* n) { return (dir_.path() + "/" + n).toStdString(); }

 private slots:
  void written_file_readsBackWithSummary_data() {
    QTest::addColumn<int>("zstd");
    QTest::newRow("zstd") << 1;
    QTest::newRow("uncompressed") << 0;
  }
  void written_file_readsBackWithSummary() {
    QFETCH(int, zstd);
    const auto p = path("sample.mcap");
    writeSample(p, zstd);
    auto r = net::McapReader::open(p);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    auto& rd = **r;
    QVERIFY(rd.hasSummary());
    QVERIFY(rd.warnings().empty());
    QCOMPARE(rd.library(), std::string("heed"));
    QCOMPARE(rd.metadata().at("run").at("scenario"), std::string("interest"));
    QCOMPARE(rd.channels().size(), std::size_t(3));
    QCOMPARE(rd.messageCount(), std::uint64_t(60));
    QCOMPARE(rd.startTime(), 1'000'000'000ull);
    QCOMPARE(rd.endTime(), 1'000'000'000ull + 59 * 10'000'000ull);
    const auto* c = rd.channelByTopic("c");
    QVERIFY(c);
    QCOMPARE(c->message_count, std::uint64_t(20));
    QCOMPARE(c->metadata.at("k"), std::string("v"));
    QCOMPARE(rd.channelByTopic("a")->schema_name, std::string("test.Text"));
    int i = 0;
    while (auto m = rd.next()) {
      QCOMPARE(std::string(m->data), payload(i));
      QCOMPARE(m->log_time, 1'000'000'000ull + i * 10'000'000ull);
      ++i;
    }
    QCOMPARE(i, 60);
  }

  void seek_toTime_startsAtFirstMessageAtOrAfterIt() {
    const auto p = path("seek.mcap");
    writeSample(p, 1);
    auto r = net::McapReader::open(p);
    QVERIFY(r.ok());
    (*r)->select({0, ~0ull, {"b"}});
    QCOMPARE((*r)->selectedCount(), std::size_t(20));
    (*r)->seek(1'000'000'000ull + 305'000'000ull);  // between messages 30 and 31
    auto m = (*r)->next();
    QVERIFY(m);
    QCOMPARE(std::string(m->data), payload(31));  // channel b carries i % 3 == 1
    (*r)->select({1'000'000'000ull + 500'000'000ull, ~0ull, {}});
    QCOMPARE((*r)->selectedCount(), std::size_t(10));
  }

  void cutOffFile_readsEveryCompleteChunk_withWarning() {
    const auto p = path("full.mcap");
    const auto ends = writeSample(p, 1);
    const std::string all = slurp(p);
    const std::uint64_t cut = (ends[3] + ends[4]) / 2;  // inside the fifth chunk
    const auto q = path("cut.mcap");
    spit(q, all.substr(0, cut));
    auto r = net::McapReader::open(q);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QVERIFY(!(*r)->hasSummary());
    QCOMPARE((*r)->messageCount(), std::uint64_t(40));
    QCOMPARE((*r)->channels().size(), std::size_t(3));
    QCOMPARE((*r)->metadata().at("run").at("scenario"), std::string("interest"));
    const auto& w = (*r)->warnings();
    QVERIFY(!w.empty());
    const QString all_w = QString::fromStdString(w.front() + "|" + w.back());
    QVERIFY2(all_w.contains("truncated") && all_w.contains("offset " + QString::number(ends[3])),
             qPrintable(all_w));
    QVERIFY2(all_w.contains("no summary"), qPrintable(all_w));
    int n = 0;
    while (auto m = (*r)->next()) QCOMPARE(std::string(m->data), payload(n++));
    QCOMPARE(n, 40);
  }

  void damagedChunk_isReportedWithOffset_andSkipped() {
    const auto p = path("crc.mcap");
    const auto ends = writeSample(p, 0);  // uncompressed: a flipped byte is a CRC mismatch
    std::string d = slurp(p);
    const std::size_t in_second_chunk = ends[0] + 300;
    d[in_second_chunk] ^= 0x5a;
    const auto q = path("crc-bad.mcap");
    spit(q, d);
    auto r = net::McapReader::open(q);
    QVERIFY(r.ok());
    int n = 0;
    while (auto m = (*r)->next()) {
      QVERIFY(std::string(m->data) != payload(10));  // the damaged chunk held 10..19
      ++n;
    }
    QCOMPARE(n, 50);
    QCOMPARE((*r)->warnings().size(), std::size_t(1));
    const auto w = QString::fromStdString((*r)->warnings()[0]);
    QVERIFY2(w.contains("CRC mismatch") && w.contains("offset " + QString::number(ends[0])),
             qPrintable(w));
  }

  void notAnMcapFile_isRefused() {
    const auto p = path("not.mcap");
    spit(p, "hello, world");
    auto r = net::McapReader::open(p);
    QVERIFY(!r.ok());
    QVERIFY(QString::fromStdString(r.message()).contains("not an MCAP file"));
    auto missing = net::McapReader::open(path("missing.mcap"));
    QVERIFY(!missing.ok());
    QVERIFY(QString::fromStdString(missing.message()).contains("cannot open"));
  }

  void writerOptions_invalid_saysWhy() {
    net::McapWriterOptions o;
    o.zstd_level = 40;
    auto w = net::McapWriter::open(path("x.mcap"), o);
    QVERIFY(!w.ok());
    QVERIFY(QString::fromStdString(w.message()).contains("zstd_level"));
  }
};

QTEST_APPLESS_MAIN(TestMcap)
#include "tst_mcap.moc"
