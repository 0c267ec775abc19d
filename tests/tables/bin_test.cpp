// .bin writer and loader: round trip, determinism, and every rejection the loader promises.
#include <gtest/gtest.h>

#include "table_fixtures.h"
#include "tables/table_bin.h"
#include "tables/table_loader.h"

namespace sbn::test {
namespace {

void put_u32(std::string& bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = char((v >> (8 * i)) & 0xffu);
}
// Rewrites the header checksum so a test reaches the check behind it.
void reseal_header(std::string& bytes) {
  uint64_t h = fnv1a64(bytes.data(), 48);
  put_u32(bytes, 48, uint32_t(h));
  put_u32(bytes, 52, uint32_t(h >> 32));
}
TableLoad parse(const std::string& bytes) { return parse_table(bytes.data(), bytes.size()); }

TEST(Bin, RoundTripIsBitExact) {
  Table t = fibonacci_table(300);
  auto dir = scratch_dir();
  write_table_bin((dir / "t.bin").string(), t);
  TableLoad r = load_table((dir / "t.bin").string());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.table.n, 300u);
  EXPECT_EQ(r.table.qs, t.qs);
  EXPECT_EQ(r.table.encoding, Encoding::Float32);
  EXPECT_EQ(r.table.checksum, table_checksum(t));
  ASSERT_EQ(r.table.xyz.size(), t.xyz.size());
  for (size_t i = 0; i < t.xyz.size(); ++i) ASSERT_EQ(bits(r.table.xyz[i]), bits(t.xyz[i])) << "float " << i;
  EXPECT_EQ(r.table.payload.size(), 300u * 12);
  EXPECT_EQ(std::memcmp(r.table.payload.data(), t.xyz.data(), 300 * 12), 0);  // little-endian host
}

TEST(Bin, LayoutIsAsDocumented) {
  std::string b = encode_table_bin(fibonacci_table(4));
  ASSERT_EQ(b.size(), 56u + 4 * 12);
  EXPECT_EQ(b.substr(0, 4), "SBNT");
  EXPECT_EQ(b.substr(4, 4), std::string("\x01\0\0\0", 4));
  EXPECT_EQ(b.substr(8, 4), std::string("\x04\x03\x02\x01", 4));
  EXPECT_EQ(b.substr(16, 4), std::string("\x04\0\0\0", 4));
  EXPECT_EQ(b.substr(32, 8), std::string("\x30\0\0\0\0\0\0\0", 8));
}

TEST(Bin, Oct32RoundTripMatchesStoredPoints) {
  Table t = fibonacci_table(500, Encoding::Oct32);
  std::string b = encode_table_bin(t);
  EXPECT_EQ(b.size(), 56u + 500 * 4);
  TableLoad r = parse(b);
  ASSERT_TRUE(r.ok()) << r.message;
  std::vector<float> expect = stored_points(t);
  for (size_t i = 0; i < expect.size(); ++i) ASSERT_EQ(bits(r.table.xyz[i]), bits(expect[i])) << "float " << i;
}

TEST(Bin, IdenticalInputsGiveIdenticalBytes) {
  EXPECT_EQ(encode_table_bin(fibonacci_table(257)), encode_table_bin(fibonacci_table(257)));
  EXPECT_EQ(encode_table_bin(fibonacci_table(257, Encoding::Oct32)),
            encode_table_bin(fibonacci_table(257, Encoding::Oct32)));
}

// sbn-bake rebuilds kept tables from loaded .bin files: that must not change a byte.
TEST(Bin, ReencodingALoadedTableGivesTheSameBytes) {
  for (Encoding e : {Encoding::Float32, Encoding::Oct32}) {
    Table t = fibonacci_table(1000, e);
    std::string b = encode_table_bin(t);
    t.xyz = parse(b).table.xyz;
    EXPECT_EQ(encode_table_bin(t), b) << encoding_name(e);
  }
}

TEST(Bin, WriterRejectsInvalidTables) {
  Table t = fibonacci_table(8);
  t.xyz[3] = 2.0f;
  EXPECT_THROW(encode_table_bin(t), std::invalid_argument);
  t = fibonacci_table(8);
  t.xyz.pop_back();
  EXPECT_THROW(encode_table_bin(t), std::invalid_argument);
  t = fibonacci_table(8);
  t.name = "gl_points";
  EXPECT_THROW(encode_table_bin(t), std::invalid_argument);
  t.name = "sbn__x";
  EXPECT_THROW(encode_table_bin(t), std::invalid_argument);
}

TEST(Loader, RejectsFlippedPayloadByte) {
  std::string b = encode_table_bin(fibonacci_table(64));
  b[56 + 100] ^= 0x10;
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::ChecksumMismatch);
  EXPECT_NE(r.message.find("checksum mismatch: stored 0x"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(", computed 0x"), std::string::npos) << r.message;
}

TEST(Loader, RejectsFlippedHeaderByte) {
  std::string b = encode_table_bin(fibonacci_table(64));
  b[26] ^= 0x01;  // inside qs
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::HeaderChecksumMismatch);
  EXPECT_EQ(r.message.rfind("header checksum mismatch: stored 0x", 0), 0u) << r.message;
}

TEST(Loader, RejectsTruncatedFile) {
  std::string b = encode_table_bin(fibonacci_table(256));
  TableLoad r = parse(b.substr(0, 100));
  EXPECT_EQ(r.error, TableError::Truncated);
  EXPECT_EQ(r.message, "truncated: file has 100 bytes, header says 3128");
  r = parse(b.substr(0, 20));
  EXPECT_EQ(r.error, TableError::Truncated);
  EXPECT_EQ(r.message, "truncated: file has 20 bytes, header needs 56");
  EXPECT_EQ(parse("").error, TableError::Truncated);
}

TEST(Loader, RejectsTrailingBytes) {
  TableLoad r = parse(encode_table_bin(fibonacci_table(16)) + "x");
  EXPECT_EQ(r.error, TableError::TrailingBytes);
  EXPECT_EQ(r.message, "trailing bytes: file has 249 bytes, header says 248");
}

TEST(Loader, RejectsBadMagic) {
  std::string b = encode_table_bin(fibonacci_table(16));
  b[0] = 'X';
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::BadMagic);
  EXPECT_EQ(r.message.rfind("bad magic", 0), 0u);
}

TEST(Loader, RejectsWrongVersion) {
  std::string b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 4, 7);
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::UnsupportedVersion);
  EXPECT_EQ(r.message, "unsupported version 7 (this loader reads version 1)");
}

TEST(Loader, RejectsBigEndianFile) {
  std::string b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 8, 0x04030201u);
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::BadEndianness);
  EXPECT_EQ(r.message, "bad endianness: file is big-endian");
}

TEST(Loader, RejectsOversizedN) {
  std::string b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 16, (1u << 20) + 1);
  reseal_header(b);
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::BadCount);
  EXPECT_EQ(r.message, "N = 1048577 is out of range 1..1048576");
}

TEST(Loader, RejectsPayloadSizeThatDisagreesWithN) {
  std::string b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 16, 15);
  reseal_header(b);
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::SizeMismatch);
  EXPECT_EQ(r.message, "size mismatch: payload is 192 bytes, N = 15 needs 180");
}

TEST(Loader, RejectsUnknownEncodingAndReserved) {
  std::string b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 12, 9);
  reseal_header(b);
  EXPECT_EQ(parse(b).error, TableError::UnsupportedEncoding);
  b = encode_table_bin(fibonacci_table(16));
  put_u32(b, 20, 2);  // bit 0 is progressive; bit 1 is unknown
  reseal_header(b);
  EXPECT_EQ(parse(b).error, TableError::BadReserved);
  EXPECT_EQ(parse(b).message, "flags field is 0x00000002: unknown bits (known: 0x00000001, progressive)");
}

TEST(Loader, RejectsNonUnitPoint) {
  Table t = fibonacci_table(16);
  std::string b = encode_table_bin(t);
  float two = 2.0f;
  std::memcpy(&b[56 + 12 * 5], &two, 4);
  uint64_t sum = fnv1a64(b.data() + 56, b.size() - 56);
  put_u32(b, 40, uint32_t(sum));
  put_u32(b, 44, uint32_t(sum >> 32));
  reseal_header(b);
  TableLoad r = parse(b);
  EXPECT_EQ(r.error, TableError::NotUnitVector);
  EXPECT_EQ(r.message.rfind("point 5 is not a unit vector", 0), 0u) << r.message;
}

TEST(Loader, RejectsNanInfiniteAndNegativeQs) {
  const double nan = std::nan(""), inf = HUGE_VAL;
  for (double qs : {nan, inf, -inf, -1.0}) {
    std::string b = encode_table_bin(fibonacci_table(16));
    const uint64_t u = std::bit_cast<uint64_t>(qs);
    put_u32(b, 24, uint32_t(u));
    put_u32(b, 28, uint32_t(u >> 32));
    reseal_header(b);
    TableLoad r = parse(b);
    EXPECT_EQ(r.error, TableError::BadQs) << qs;
    EXPECT_EQ(r.message.rfind("qs is ", 0), 0u) << r.message;
    EXPECT_STREQ(table_error_name(r.error), "bad-qs");
  }
}

TEST(Loader, ReportsMissingFile) {
  TableLoad r = load_table("/nonexistent/sbn.bin");
  EXPECT_EQ(r.error, TableError::CannotOpen);
  EXPECT_STREQ(table_error_name(r.error), "cannot-open");
}

TEST(Loader, Fnv1aMatchesPublishedVectors) {
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace sbn::test
