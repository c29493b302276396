// MCAP records one by one (write → parse gives the record back; a cut or damaged record is
// refused with an error naming the record, its offset and the field) and the byte sources
// the reader reads through.
#include <QtTest>

#include <cstring>
#include <fstream>
#include <variant>

#include "net/mcap/byte_source.h"
#include "net/mcap/mcap_reader.h"
#include "net/mcap/mcap_records.h"

using namespace heed;
namespace mcap = net::mcap;

namespace {
std::string sourcePath(const char* rel) { return std::string(HEED_SOURCE_DIR) + "/" + rel; }

using AnyRecord =
    std::variant<mcap::Header, mcap::Footer, mcap::Schema, mcap::Channel, mcap::Message,
                 mcap::Chunk, mcap::MessageIndex, mcap::ChunkIndex, mcap::Attachment,
                 mcap::AttachmentIndex, mcap::Statistics, mcap::Metadata, mcap::MetadataIndex,
                 mcap::SummaryOffset, mcap::DataEnd>;

// Every record with every field set to something other than its default.
std::vector<std::pair<const char*, AnyRecord>> samples() {
  return {
      {"header", mcap::Header{"ros2", "heed 1.0"}},
      {"footer", mcap::Footer{1234, 5678, 0xDEADBEEF}},
      {"schema", mcap::Schema{7, "heed.v1.Tracks", "protobuf", std::string("\0\x01\x02", 3)}},
      {"channel", mcap::Channel{3, 7, "/tracks", "protobuf", {{"a", "1"}, {"rate", "15"}}}},
      {"message", mcap::Message{3, 42, 1'000'000'001, 1'000'000'002, "payload bytes"}},
      {"chunk", mcap::Chunk{10, 20, 300, 0x01020304, "zstd", "compressed records"}},
      {"message index", mcap::MessageIndex{3, {{10, 0}, {15, 99}, {20, 250}}}},
      {"chunk index",
       mcap::ChunkIndex{10, 20, 4096, 800, {{1, 4900}, {3, 4950}}, 120, "zstd", 700, 2000}},
      {"attachment", mcap::Attachment{5, 6, "calib.yaml", "text/yaml", "fx: 500", 0xCAFE}},
      {"attachment index", mcap::AttachmentIndex{100, 90, 5, 6, 7, "calib.yaml", "text/yaml"}},
      {"statistics", mcap::Statistics{43, 2, 3, 1, 2, 4, 500, 3000, {{1, 27}, {2, 14}, {3, 2}}}},
      {"metadata", mcap::Metadata{"run", {{"scenario", "interest"}, {"seed", "7"}}}},
      {"metadata index", mcap::MetadataIndex{2048, 60, "run"}},
      {"summary offset", mcap::SummaryOffset{0x08, 9000, 450}},
      {"data end", mcap::DataEnd{0x12345678}},
  };
}

std::string bytesOf(const AnyRecord& r) {
  std::string out;
  std::visit([&](const auto& rec) { mcap::write(out, rec); }, r);
  return out;
}
}  // namespace

class TestMcapRecords : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* n) { return (dir_.path() + "/" + n).toStdString(); }

  static void addSamples() {
    QTest::addColumn<int>("index");
    const auto all = samples();
    for (std::size_t i = 0; i < all.size(); ++i) QTest::newRow(all[i].first) << static_cast<int>(i);
  }

 private slots:
  void opCode_values_matchTheSpec() {
    QCOMPARE(static_cast<int>(mcap::OpCode::Header), 0x01);
    QCOMPARE(static_cast<int>(mcap::OpCode::Chunk), 0x06);
    QCOMPARE(static_cast<int>(mcap::OpCode::MetadataIndex), 0x0D);
    QCOMPARE(static_cast<int>(mcap::OpCode::DataEnd), 0x0F);
    QCOMPARE(mcap::recordName(0x08), std::string("chunk index record"));
    QCOMPARE(mcap::recordName(42), std::string("record (opcode 42)"));
  }

  void record_writeThenParse_givesItBack_data() { addSamples(); }
  void record_writeThenParse_givesItBack() {
    QFETCH(int, index);
    const AnyRecord sample = samples()[static_cast<std::size_t>(index)].second;
    const std::string bytes = bytesOf(sample);
    std::visit(
        [&](const auto& rec) {
          using R = std::decay_t<decltype(rec)>;
          QCOMPARE(static_cast<std::uint8_t>(bytes[0]), static_cast<std::uint8_t>(R::kOpCode));
          std::uint64_t len = 0;
          std::memcpy(&len, bytes.data() + 1, 8);
          QCOMPARE(len, static_cast<std::uint64_t>(bytes.size() - 9));
          auto back = mcap::parseRecord<R>(bytes, 100);
          QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
          QVERIFY(*back == rec);
        },
        sample);
  }

  // Every cut of a record's content before its last field ends is refused with an error that
  // names the record kind and its offset; a Message's data is the rest of the record, so a
  // cut inside the data only shortens it.
  void record_cutAnywhere_isRefusedNamingRecordAndOffset_data() { addSamples(); }
  void record_cutAnywhere_isRefusedNamingRecordAndOffset() {
    QFETCH(int, index);
    const AnyRecord sample = samples()[static_cast<std::size_t>(index)].second;
    const std::string bytes = bytesOf(sample);
    const std::string_view content = std::string_view(bytes).substr(9);
    std::visit(
        [&](const auto& rec) {
          using R = std::decay_t<decltype(rec)>;
          const std::string kind = mcap::recordName(static_cast<std::uint8_t>(R::kOpCode));
          std::size_t must_fail = content.size();
          if constexpr (std::is_same_v<R, mcap::Message>) must_fail = R::kFixedLength;
          for (std::size_t n = 0; n < must_fail; ++n) {
            auto r = mcap::parse<R>(content.substr(0, n), 1234);
            QVERIFY2(!r.ok(), qPrintable(QString("cut at %1 parsed").arg(n)));
            const QString msg = QString::fromStdString(r.message());
            QVERIFY2(msg.startsWith(QString::fromStdString(kind) + " at offset 1234: its '"),
                     qPrintable(msg));
          }
          for (std::size_t n = 0; n < bytes.size(); ++n)
            QVERIFY(!mcap::parseRecord<R>(std::string_view(bytes).substr(0, n), 7).ok());
        },
        sample);
  }

  void schema_nameLengthPastTheEnd_errorNamesTheField() {
    std::string bytes;
    mcap::write(bytes, mcap::Schema{1, "heed.v1.Tracks", "protobuf", "x"});
    bytes[9 + 2 + 3] = '\x7f';  // the name's uint32 length, high byte
    auto r = mcap::parseRecord<mcap::Schema>(bytes, 4321);
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.message()),
             QString("schema record at offset 4321: its 'name' field runs past the record's end "
                     "(truncated or damaged)"));
  }

  void parseRecord_wrongKindOrTrailingBytes_isRefused() {
    std::string bytes;
    mcap::write(bytes, mcap::DataEnd{5});
    QVERIFY(!mcap::parseRecord<mcap::Footer>(bytes, 0).ok());
    QVERIFY(mcap::parseRecord<mcap::DataEnd>(bytes, 0).ok());
    QVERIFY(!mcap::parseRecord<mcap::DataEnd>(bytes + "x", 0).ok());
  }

  void readRecord_framesRecordsInTurn_withFileOffsets() {
    std::string bytes;
    mcap::write(bytes, mcap::Header{"", "heed"});
    const auto second = bytes.size();
    mcap::write(bytes, mcap::DataEnd{9});
    net::detail::mcap::Cursor c{bytes};
    auto a = mcap::readRecord(c, 8);
    auto b = mcap::readRecord(c, 8);
    QVERIFY(a && b);
    QCOMPARE(a->opcode, std::uint8_t(0x01));
    QCOMPARE(a->offset, std::uint64_t(8));
    QCOMPARE(b->opcode, std::uint8_t(0x0F));
    QCOMPARE(b->offset, std::uint64_t(8 + second));
    QCOMPARE(c.left(), std::size_t(0));
    net::detail::mcap::Cursor cut{std::string_view(bytes).substr(0, bytes.size() - 1)};
    QVERIFY(mcap::readRecord(cut));
    QVERIFY(!mcap::readRecord(cut));
  }

  void byteSources_fileAndMemory_readTheSameBytes() {
    const auto p = path("bytes.bin");
    const std::string data = "0123456789";
    std::ofstream(p, std::ios::binary) << data;
    auto file = mcap::openFileSource(p);
    QVERIFY(file.ok());
    auto memory = mcap::memorySource(data);
    for (auto* src : {file->get(), memory.get()}) {
      std::string out;
      QCOMPARE(src->size(), std::uint64_t(10));
      QVERIFY(src->read(3, 4, out));
      QCOMPARE(out, std::string("3456"));
      QVERIFY(src->read(10, 0, out));
      QVERIFY(!src->read(8, 3, out));
      QVERIFY(!src->read(11, 0, out));
    }
    auto missing = mcap::openFileSource(path("missing.bin"));
    QVERIFY(!missing.ok());
    QVERIFY(QString::fromStdString(missing.message()).startsWith("cannot open "));
  }

  // A message index entry pointing past its chunk's data (one damaged byte) was read out of
  // bounds; it is a warning now. The file is the fuzz regression input.
  void messageIndexPastChunk_isWarned_notRead() {
    auto r = net::McapReader::open(
        sourcePath("tests/fuzz/regressions/mcap/message-index-offset-past-chunk.mcap"));
    QVERIFY(r.ok());
    while ((*r)->next()) {
    }
    bool warned = false;
    for (const auto& w : (*r)->warnings())
      warned = warned || w.find("bad message index") != std::string::npos;
    QVERIFY(warned);
  }
};

QTEST_APPLESS_MAIN(TestMcapRecords)
#include "tst_mcap_records.moc"
