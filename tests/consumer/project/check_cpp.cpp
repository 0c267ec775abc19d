// A C++ renderer's view: every table of sbn_tables.h (included here and in
// check_cpp_list.cpp) equals its .bin as read by sbn::load_table.
// usage: check_cpp DATA_DIR
#include <cstdio>
#include <cstring>
#include <string>

#include <sbn/table_loader.h>

#include "sbn_tables.h"

const sbn_table_entry* list_from_other_unit();

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: check_cpp DATA_DIR\n");
    return 2;
  }
  if (list_from_other_unit()[0].n != sbn_tables_list[0].n) return 1;
  for (const sbn_table_entry& e : sbn_tables_list) {
    char name[32];
    std::snprintf(name, sizeof name, "/sbn_%04u.bin", e.n);
    std::string path = argv[1] + std::string(name);
    sbn::TableLoad r = sbn::load_table(path);
    if (!r.ok()) {
      std::fprintf(stderr, "check_cpp: %s: %s\n", path.c_str(), r.message.c_str());
      return 1;
    }
    if (r.table.n != e.n || r.table.qs != e.qs || std::memcmp(r.table.xyz.data(), e.xyz, 12 * size_t(e.n)) != 0) {
      std::fprintf(stderr, "check_cpp: sbn_tables.h and %s differ\n", path.c_str());
      return 1;
    }
  }
  std::printf("check_cpp: %d tables of sbn_tables.h equal their .bin files\n", SBN_TABLES_COUNT);
  return 0;
}
