// The C API (table_loader_c.h) over the C++ loader. No exception crosses into C.
#include "table_loader_c.h"

#include <cstring>
#include <new>

#include "table_loader.h"

struct sbn_table {
  sbn::LoadedTable table;
};

namespace {

// A switch without default: -Wswitch flags a TableError this file does not map yet.
sbn_table_error to_c(sbn::TableError e) {
  switch (e) {
    case sbn::TableError::None: return SBN_TABLE_OK;
    case sbn::TableError::CannotOpen: return SBN_TABLE_CANNOT_OPEN;
    case sbn::TableError::Truncated: return SBN_TABLE_TRUNCATED;
    case sbn::TableError::BadMagic: return SBN_TABLE_BAD_MAGIC;
    case sbn::TableError::BadEndianness: return SBN_TABLE_BAD_ENDIANNESS;
    case sbn::TableError::UnsupportedVersion: return SBN_TABLE_UNSUPPORTED_VERSION;
    case sbn::TableError::HeaderChecksumMismatch: return SBN_TABLE_HEADER_CHECKSUM_MISMATCH;
    case sbn::TableError::UnsupportedEncoding: return SBN_TABLE_UNSUPPORTED_ENCODING;
    case sbn::TableError::BadReserved: return SBN_TABLE_BAD_RESERVED;
    case sbn::TableError::BadCount: return SBN_TABLE_BAD_COUNT;
    case sbn::TableError::SizeMismatch: return SBN_TABLE_SIZE_MISMATCH;
    case sbn::TableError::TrailingBytes: return SBN_TABLE_TRAILING_BYTES;
    case sbn::TableError::ChecksumMismatch: return SBN_TABLE_CHECKSUM_MISMATCH;
    case sbn::TableError::NotUnitVector: return SBN_TABLE_NOT_UNIT_VECTOR;
    case sbn::TableError::BadQs: return SBN_TABLE_BAD_QS;
  }
  return SBN_TABLE_OTHER_ERROR;
}

void put_message(const char* text, char* message, size_t size) {
  if (!message || size == 0) return;
  size_t n = std::strlen(text);
  if (n >= size) n = size - 1;
  std::memcpy(message, text, n);
  message[n] = '\0';
}

template <class Load>
sbn_table_error finish(Load load, sbn_table** out, char* message, size_t message_size) {
  if (out) *out = nullptr;
  if (!out) {
    put_message("out is NULL", message, message_size);
    return SBN_TABLE_OTHER_ERROR;
  }
  try {
    sbn::TableLoad r = load();
    if (!r.ok()) {
      put_message(r.message.c_str(), message, message_size);
      return to_c(r.error);
    }
    *out = new sbn_table{std::move(r.table)};
    put_message("", message, message_size);
    return SBN_TABLE_OK;
  } catch (const std::bad_alloc&) {
    put_message("out of memory", message, message_size);
    return SBN_TABLE_OUT_OF_MEMORY;
  } catch (...) {
    put_message("unexpected error in the table loader", message, message_size);
    return SBN_TABLE_OTHER_ERROR;
  }
}

}  // namespace

extern "C" {

sbn_table_error sbn_table_load(const char* path, sbn_table** out, char* message, size_t message_size) {
  if (!path) {
    if (out) *out = nullptr;
    put_message("path is NULL", message, message_size);
    return SBN_TABLE_CANNOT_OPEN;
  }
  return finish([&] { return sbn::load_table(path); }, out, message, message_size);
}

sbn_table_error sbn_table_parse(const void* data, size_t size, sbn_table** out, char* message, size_t message_size) {
  return finish([&] { return sbn::parse_table(data, data ? size : 0); }, out, message, message_size);
}

void sbn_table_free(sbn_table* table) { delete table; }

// Every accessor takes NULL (a failed load leaves *out NULL) and answers 0 / NULL.
uint32_t sbn_table_n(const sbn_table* t) { return t ? t->table.n : 0; }
double sbn_table_qs(const sbn_table* t) { return t ? t->table.qs : 0.0; }
uint32_t sbn_table_flags(const sbn_table* t) { return t ? t->table.flags : 0; }
static_assert(SBN_TABLE_FLAG_PROGRESSIVE == sbn::kTableFlagProgressive, "the C flag bits are the loader's");
uint32_t sbn_table_encoding(const sbn_table* t) { return t ? static_cast<uint32_t>(t->table.encoding) : 0; }
uint64_t sbn_table_checksum(const sbn_table* t) { return t ? t->table.checksum : 0; }
const float* sbn_table_xyz(const sbn_table* t) { return t ? t->table.xyz.data() : nullptr; }
const void* sbn_table_payload(const sbn_table* t, size_t* size) {
  if (size) *size = t ? t->table.payload.size() : 0;
  return t ? t->table.payload.data() : nullptr;
}

const char* sbn_table_error_name(sbn_table_error e) {
  using E = sbn::TableError;
  for (E x : {E::None, E::CannotOpen, E::Truncated, E::BadMagic, E::BadEndianness, E::UnsupportedVersion,
              E::HeaderChecksumMismatch, E::UnsupportedEncoding, E::BadReserved, E::BadCount, E::SizeMismatch,
              E::TrailingBytes, E::ChecksumMismatch, E::NotUnitVector, E::BadQs})
    if (to_c(x) == e) return sbn::table_error_name(x);
  if (e == SBN_TABLE_OUT_OF_MEMORY) return "out-of-memory";
  if (e == SBN_TABLE_OTHER_ERROR) return "other-error";
  return "unknown";
}

}  // extern "C"
