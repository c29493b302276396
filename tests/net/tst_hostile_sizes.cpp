// Hostile sizes (issue 13): recordings and messages that claim a huge length are refused
// before anything that size is allocated. Each crafted input is read while the process's peak
// resident memory is watched; what was skipped is reported with its offset and its claim.
#include <QtTest>

#include <cstdint>
#include <fstream>

#include <google/protobuf/stubs/logging.h>

#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/detail/mcap_format.h"
#include "net/mcap/mcap_reader.h"
#include "support/peak_rss.h"

using namespace heed;
namespace m = net::detail::mcap;

namespace {
constexpr double kMaxGrowthMb = 64;  // far below every claim below
constexpr std::uint64_t kTiB = 1ull << 40;

// The start of an MCAP file: magic and Header record.
std::string mcapStart() {
  std::string s(m::kMagic, 8);
  const auto at = m::beginRecord(s, m::OpCode::Header);
  m::putStr(s, "");
  m::putStr(s, "hostile");
  m::endRecord(s, at);
  return s;
}

// A Chunk record; `claimed_length` replaces the record's true length when non-zero.
std::string chunk(std::uint64_t uncompressed, const std::string& compression,
                  const std::string& records, std::uint64_t claimed_length = 0) {
  std::string s;
  const auto at = m::beginRecord(s, m::OpCode::Chunk);
  m::put64(s, 0);
  m::put64(s, 1000);
  m::put64(s, uncompressed);
  m::put32(s, 0);
  m::putStr(s, compression);
  m::put64(s, records.size());
  s += records;
  m::endRecord(s, at);
  if (claimed_length) std::memcpy(s.data() + 1, &claimed_length, 8);
  return s;
}

// A zstd frame whose header declares `content` bytes and that holds 4.
std::string lyingZstdFrame(std::uint64_t content) {
  std::string f("\x28\xb5\x2f\xfd", 4);
  f += '\xe0';  // single segment, 8-byte content size
  f.append(reinterpret_cast<const char*>(&content), 8);
  f += std::string("\x21\x00\x00", 3);  // last block, raw, 4 bytes
  f += "heed";
  return f;
}

// Protocol buffer wire format, enough to write an Image / QuantizedGrid by hand.
void varint(std::string& s, std::uint64_t v) {
  while (v >= 0x80) {
    s += static_cast<char>(v | 0x80);
    v >>= 7;
  }
  s += static_cast<char>(v);
}
void field(std::string& s, int number, std::uint64_t v) {
  varint(s, number << 3);
  varint(s, v);
}
void field(std::string& s, int number, const std::string& bytes) {
  varint(s, (number << 3) | 2);
  varint(s, bytes.size());
  s += bytes;
}

struct Read {
  bool opened = false;
  std::size_t messages = 0;
  std::vector<std::string> warnings;
  std::string error;
};
Read readAll(const std::string& bytes) {
  Read r;
  auto reader = net::McapReader::openBytes(bytes, "hostile.mcap");
  if (!reader) {
    r.error = reader.message();
    return r;
  }
  r.opened = true;
  while ((*reader)->next()) ++r.messages;
  r.warnings = (*reader)->warnings();
  return r;
}
bool anyContains(const std::vector<std::string>& v, const std::string& a, const std::string& b) {
  for (const auto& w : v)
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  return false;
}
}  // namespace

class TestHostileSizes : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { google::protobuf::SetLogHandler(nullptr); }

  void mcap_hugeClaims_refusedBeforeAllocating_data() {
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("reported");  // what the warning names besides the offset
    const std::string start = mcapStart();
    const std::string offset = std::to_string(start.size());
    QTest::newRow("chunk record claims 1 TiB")
        << QByteArray::fromStdString(start + chunk(10, "", "0123456789", kTiB))
        << QString::number(kTiB);
    QTest::newRow("chunk record claims 4 GB")
        << QByteArray::fromStdString(start + chunk(10, "", "0123456789", 4ull << 30))
        << QString::number(4ull << 30);
    QTest::newRow("chunk claims 1 TiB uncompressed")
        << QByteArray::fromStdString(start + chunk(kTiB, "zstd", lyingZstdFrame(kTiB)))
        << QString::number(kTiB);
    QTest::newRow("zstd frame claims 1.5 GB")
        << QByteArray::fromStdString(start +
                                     chunk(1536ull << 20, "zstd", lyingZstdFrame(1536ull << 20)))
        << QString("decompress");
    QTest::newRow("uncompressed chunk claims 1.5 GB")
        << QByteArray::fromStdString(start + chunk(1536ull << 20, "", "0123456789"))
        << QString("size differs");
  }
  void mcap_hugeClaims_refusedBeforeAllocating() {
    QFETCH(QByteArray, file);
    QFETCH(QString, reported);
    const test::PeakRss rss;
    const Read r = readAll(file.toStdString());
    const double grew = rss.growthMb();
    QVERIFY2(r.opened, r.error.c_str());
    QCOMPARE(r.messages, std::size_t{0});
    QVERIFY2(anyContains(r.warnings, "offset " + std::to_string(mcapStart().size()),
                         reported.toStdString()),
             r.warnings.empty() ? "no warning" : r.warnings.front().c_str());
    qInfo("%s: peak RSS +%.1f MB; %s", QTest::currentDataTag(), grew, r.warnings.front().c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < kMaxGrowthMb, qPrintable(QString::number(grew) + " MB"));
  }

  void sensorFrame_rawImageClaimsHalfAGigabyte_refusedBeforeAllocating() {
    std::string image;
    field(image, 1, 3);  // RAW_ZSTD
    field(image, 2, lyingZstdFrame(11000ull * 11000 * 4));
    field(image, 3, 11000);
    field(image, 4, 11000);
    field(image, 5, 1);
    field(image, 6, 3);  // F32
    std::string frame;
    field(frame, 2, 2);  // RGBD
    field(frame, 7, image);
    const test::PeakRss rss;
    auto f = net::decodeSensorFrame(frame);
    const double grew = rss.growthMb();
    QVERIFY(!f.ok());
    QVERIFY2(QString::fromStdString(f.message()).contains("depth image"), f.message().c_str());
    qInfo("11000x11000 float depth, 4 bytes held: peak RSS +%.1f MB; %s", grew,
          f.message().c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < kMaxGrowthMb, qPrintable(QString::number(grew) + " MB"));
  }

  void planViewMaps_hugeGrids_refusedBeforeAllocating_data() {
    QTest::addColumn<int>("rows");
    QTest::addColumn<int>("cols");
    QTest::addColumn<QString>("reported");
    QTest::newRow("100000 x 100000") << 100000 << 100000 << "out of range";
    QTest::newRow("4096 x 4096, 4 bytes held") << 4096 << 4096 << "zstd";
  }
  void planViewMaps_hugeGrids_refusedBeforeAllocating() {
    QFETCH(int, rows);
    QFETCH(int, cols);
    QFETCH(QString, reported);
    std::string grid;
    field(grid, 1, 16);
    field(grid, 4, 1);
    field(grid, 5, lyingZstdFrame(std::uint64_t(rows) * cols * 2));
    field(grid, 6, rows);
    field(grid, 7, cols);
    std::string maps;
    for (int f : {3, 4, 5}) field(maps, f, grid);
    const test::PeakRss rss;
    auto d = net::decodePlanViewMaps(maps);
    const double grew = rss.growthMb();
    QVERIFY(!d.ok());
    QVERIFY2(QString::fromStdString(d.message()).contains(reported), d.message().c_str());
    qInfo("%s: peak RSS +%.1f MB; %s", QTest::currentDataTag(), grew, d.message().c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < 8, qPrintable(QString::number(grew) + " MB"));  // one grid is 32 MB
  }

  void cameraImage_pngHeaderClaims16384Square_boundedMemory() {
    // A PNG signature and IHDR claiming 16384 x 16384 RGB, then nothing.
    std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x40\0\0\0\x40\0\x08\x02\0\0\0", 29);
    png += std::string(4, '\0');
    std::string image;
    field(image, 1, 1);  // PNG
    field(image, 2, png);
    field(image, 3, 16384);
    field(image, 4, 16384);
    field(image, 5, 3);
    field(image, 6, 1);
    std::string frame;
    field(frame, 2, 1);  // STEREO
    field(frame, 3, image);
    field(frame, 4, image);
    const test::PeakRss rss;
    auto f = net::decodeSensorFrame(frame);
    const double grew = rss.growthMb();
    QVERIFY(!f.ok());
    qInfo("PNG claiming 16384x16384: peak RSS +%.1f MB; %s", grew, f.message().c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < kMaxGrowthMb, qPrintable(QString::number(grew) + " MB"));
  }
};

QTEST_GUILESS_MAIN(TestHostileSizes)
#include "tst_hostile_sizes.moc"
