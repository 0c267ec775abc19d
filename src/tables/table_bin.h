#pragma once
// Writer of the .bin format that table_loader.h reads (layout in docs/table-format.md).
#include <cstdint>
#include <string>

#include "tables/table.h"

namespace sbn {

// The complete file image; same table, same bytes. Validates the table first
// (std::invalid_argument).
std::string encode_table_bin(const Table& table);

// FNV-1a 64 of the payload encode_table_bin would store (the header's _CHECKSUM).
uint64_t table_checksum(const Table& table);

// encode_table_bin, then sbn::write_file_atomically (std::runtime_error on I/O failure).
void write_table_bin(const std::string& path, const Table& table);

}  // namespace sbn
