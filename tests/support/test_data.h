#pragma once
// Test data that may be absent on a developer's machine: the shared data folder
// (HEED_SHARED_DATA), the public-domain photos and the cascades of Debian packages. Without
// HEED_REQUIRE_DATA a missing file skips its test; with HEED_REQUIRE_DATA=1 (as .ci/run sets
// it) the test fails and names what is missing, so a run without its data cannot pass green.
#include <QtTest>
#include <cstdlib>
#include <cstring>

namespace heed::test {

inline bool dataRequired() {
  const char* v = std::getenv("HEED_REQUIRE_DATA");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

}  // namespace heed::test

#define HEED_MISSING_DATA(message)                                                    \
  do {                                                                                \
    if (::heed::test::dataRequired())                                                 \
      QFAIL(qPrintable(QString("HEED_REQUIRE_DATA: ") + QString::fromUtf8(message))); \
    QSKIP(message);                                                                   \
  } while (false)
