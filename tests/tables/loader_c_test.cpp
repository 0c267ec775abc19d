// The C API gives what the C++ loader gives: same points, same errors and messages.
#include <gtest/gtest.h>

#include "table_fixtures.h"
#include "tables/table_bin.h"
#include "tables/table_loader_c.h"

namespace sbn::test {
namespace {

TEST(LoaderC, LoadsWhatTheCxxLoaderLoads) {
  auto dir = scratch_dir();
  for (Encoding enc : {Encoding::Float32, Encoding::Oct32}) {
    std::string bin = (dir / "t.bin").string();
    write_table_bin(bin, fibonacci_table(300, enc));
    TableLoad cxx = load_table(bin);
    ASSERT_TRUE(cxx.ok());
    sbn_table* t = nullptr;
    char why[64] = "untouched";
    ASSERT_EQ(sbn_table_load(bin.c_str(), &t, why, sizeof why), SBN_TABLE_OK);
    ASSERT_NE(t, nullptr);
    EXPECT_STREQ(why, "");
    EXPECT_EQ(sbn_table_n(t), 300u);
    EXPECT_EQ(sbn_table_qs(t), cxx.table.qs);
    EXPECT_EQ(sbn_table_encoding(t), enc == Encoding::Oct32 ? uint32_t(SBN_TABLE_OCT32) : uint32_t(SBN_TABLE_FLOAT32));
    EXPECT_EQ(sbn_table_checksum(t), cxx.table.checksum);
    EXPECT_EQ(std::memcmp(sbn_table_xyz(t), cxx.table.xyz.data(), 300 * 12), 0);
    size_t size = 0;
    const void* payload = sbn_table_payload(t, &size);
    ASSERT_EQ(size, cxx.table.payload.size());
    EXPECT_EQ(std::memcmp(payload, cxx.table.payload.data(), size), 0);
    sbn_table_free(t);

    std::string bytes = read_text(bin);  // the same from memory
    ASSERT_EQ(sbn_table_parse(bytes.data(), bytes.size(), &t, nullptr, 0), SBN_TABLE_OK);
    EXPECT_EQ(sbn_table_checksum(t), cxx.table.checksum);
    sbn_table_free(t);
  }
}

// A failed load leaves the table NULL; every accessor must take that without a crash.
TEST(LoaderC, AccessorsTakeNull) {
  sbn_table* t = reinterpret_cast<sbn_table*>(&t);  // overwritten with NULL by the failed load
  ASSERT_NE(sbn_table_load("/nonexistent.bin", &t, nullptr, 0), SBN_TABLE_OK);
  ASSERT_EQ(t, nullptr);
  EXPECT_EQ(sbn_table_n(t), 0u);
  EXPECT_EQ(sbn_table_qs(t), 0.0);
  EXPECT_EQ(sbn_table_encoding(t), 0u);
  EXPECT_EQ(sbn_table_checksum(t), 0u);
  EXPECT_EQ(sbn_table_flags(t), 0u);
  EXPECT_EQ(sbn_table_xyz(t), nullptr);
  size_t size = 123;
  EXPECT_EQ(sbn_table_payload(t, &size), nullptr);
  EXPECT_EQ(size, 0u);
  EXPECT_EQ(sbn_table_payload(t, nullptr), nullptr);
  sbn_table_free(t);
}

TEST(LoaderC, ErrorsCarryTheLoadersCodeAndMessage) {
  auto dir = scratch_dir();
  std::string bin = (dir / "t.bin").string();
  write_table_bin(bin, fibonacci_table(16));
  std::string bytes = read_text(bin);
  bytes[60] ^= 1;                                       // a payload byte: checksum mismatch
  sbn_table* t = reinterpret_cast<sbn_table*>(&bytes);  // must be reset to NULL
  char why[256];
  EXPECT_EQ(sbn_table_parse(bytes.data(), bytes.size(), &t, why, sizeof why), SBN_TABLE_CHECKSUM_MISMATCH);
  EXPECT_EQ(t, nullptr);
  EXPECT_EQ(std::string(why), parse_table(bytes.data(), bytes.size()).message);
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_CHECKSUM_MISMATCH), "checksum-mismatch");

  char small[10];  // cut, still terminated
  EXPECT_EQ(sbn_table_load((dir / "missing.bin").c_str(), &t, small, sizeof small), SBN_TABLE_CANNOT_OPEN);
  EXPECT_EQ(std::string(small), std::string("cannot open file").substr(0, 9));
  EXPECT_EQ(sbn_table_parse(bytes.data(), 20, &t, why, sizeof why), SBN_TABLE_TRUNCATED);
  EXPECT_STREQ(why, "truncated: file has 20 bytes, header needs 56");
  EXPECT_EQ(sbn_table_parse(nullptr, 100, &t, why, sizeof why), SBN_TABLE_TRUNCATED);  // NULL data is empty
  EXPECT_EQ(sbn_table_load(nullptr, &t, why, sizeof why), SBN_TABLE_CANNOT_OPEN);
  EXPECT_EQ(sbn_table_load(bin.c_str(), nullptr, why, sizeof why), SBN_TABLE_OTHER_ERROR);
  sbn_table_free(nullptr);
}

TEST(LoaderC, EveryErrorHasTheCxxName) {
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_OK), "ok");
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_NOT_UNIT_VECTOR), "not-unit-vector");
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_BAD_QS), table_error_name(TableError::BadQs));
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_BAD_MAGIC), table_error_name(TableError::BadMagic));
  EXPECT_STREQ(sbn_table_error_name(SBN_TABLE_OUT_OF_MEMORY), "out-of-memory");
  EXPECT_STREQ(sbn_table_error_name(static_cast<sbn_table_error>(99)), "unknown");
}

}  // namespace
}  // namespace sbn::test
