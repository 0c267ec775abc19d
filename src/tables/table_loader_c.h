/* C API of the sbn table loader (table_loader.h): for renderers written in C.
 * Same checks and messages as the C++ loader; format in docs/table-format.md.
 *
 *   sbn_table* t = NULL;
 *   char why[256];
 *   if (sbn_table_load("sbn_0256.bin", &t, why, sizeof why) != SBN_TABLE_OK) { fprintf(stderr, "%s\n", why); ... }
 *   const float* xyz = sbn_table_xyz(t);   3 * sbn_table_n(t) floats
 *   sbn_table_free(t);
 *
 * Link sbn::table_loader (CMake) or `pkg-config --libs --static sbn` (it is C++ inside). */
#ifndef SBN_TABLE_LOADER_C_H
#define SBN_TABLE_LOADER_C_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One value per sbn::TableError, in the same order, plus out-of-memory. */
typedef enum sbn_table_error {
  SBN_TABLE_OK = 0,
  SBN_TABLE_CANNOT_OPEN = 1,
  SBN_TABLE_TRUNCATED = 2,
  SBN_TABLE_BAD_MAGIC = 3,
  SBN_TABLE_BAD_ENDIANNESS = 4,
  SBN_TABLE_UNSUPPORTED_VERSION = 5,
  SBN_TABLE_HEADER_CHECKSUM_MISMATCH = 6,
  SBN_TABLE_UNSUPPORTED_ENCODING = 7,
  SBN_TABLE_BAD_RESERVED = 8,
  SBN_TABLE_BAD_COUNT = 9,
  SBN_TABLE_SIZE_MISMATCH = 10,
  SBN_TABLE_TRAILING_BYTES = 11,
  SBN_TABLE_CHECKSUM_MISMATCH = 12,
  SBN_TABLE_NOT_UNIT_VECTOR = 13,
  SBN_TABLE_BAD_QS = 14, /* qs is NaN, infinite or negative (sbn::TableError::BadQs) */
  SBN_TABLE_OUT_OF_MEMORY = 15,
  SBN_TABLE_OTHER_ERROR = 16 /* an error this header does not know (a newer loader) */
} sbn_table_error;

/* Payload encodings (the .bin's encoding field). */
enum { SBN_TABLE_FLOAT32 = 0, SBN_TABLE_OCT32 = 1 };
/* Bits of the .bin's flags word. PROGRESSIVE: every prefix of the first K points is a good
 * K-point set (docs/progressive.md). */
enum { SBN_TABLE_FLAG_PROGRESSIVE = 1 };

/* A loaded, verified table. Opaque; free with sbn_table_free. */
typedef struct sbn_table sbn_table;

/* Read and verify a .bin file (sbn_table_load) or a whole .bin image in memory
 * (sbn_table_parse). On success *out is the table and SBN_TABLE_OK is returned; on failure
 * *out is NULL and, if message is not NULL, message gets one line saying what is wrong
 * (cut to message_size - 1 characters, always terminated). */
sbn_table_error sbn_table_load(const char* path, sbn_table** out, char* message, size_t message_size);
sbn_table_error sbn_table_parse(const void* data, size_t size, sbn_table** out, char* message, size_t message_size);
void sbn_table_free(sbn_table* table); /* NULL is fine */

/* The accessors below take NULL too (a failed load leaves the table NULL): they then return
 * 0, or NULL for the pointers (and *size = 0). */
uint32_t sbn_table_n(const sbn_table* table);
double sbn_table_qs(const sbn_table* table);
uint32_t sbn_table_encoding(const sbn_table* table); /* SBN_TABLE_FLOAT32 or SBN_TABLE_OCT32 */
uint64_t sbn_table_checksum(const sbn_table* table); /* FNV-1a 64 of the payload (the headers' _CHECKSUM) */
uint32_t sbn_table_flags(const sbn_table* table);    /* SBN_TABLE_FLAG_* bits */
/* 3 * n floats, x y z per point, decoded; valid until sbn_table_free. */
const float* sbn_table_xyz(const sbn_table* table);
/* The stored payload bytes (what the storage-buffer path binds); *size gets their count. */
const void* sbn_table_payload(const sbn_table* table, size_t* size);

/* Stable lower-case name of an error, e.g. "checksum-mismatch" (as table_error_name). */
const char* sbn_table_error_name(sbn_table_error error);

#ifdef __cplusplus
}
#endif

#endif /* SBN_TABLE_LOADER_C_H */
