/* A C renderer's view: the small table as a header array, the same table through the C
 * loader API, and both must agree bit for bit (points and checksum).
 * usage: check_c DATA_DIR   (the directory holding sbn_0032.bin) */
#include <stdio.h>
#include <string.h>

#include <sbn/table_loader_c.h>

#include "sbn_0032.h"

int main(int argc, char** argv) {
  char path[4096], why[256];
  sbn_table* t = NULL;
  if (argc != 2) {
    fprintf(stderr, "usage: check_c DATA_DIR\n");
    return 2;
  }
  snprintf(path, sizeof path, "%s/sbn_0032.bin", argv[1]);
  if (sbn_table_load(path, &t, why, sizeof why) != SBN_TABLE_OK) {
    fprintf(stderr, "check_c: %s: %s\n", path, why);
    return 1;
  }
  if (sbn_table_n(t) != SBN_0032_N || sbn_table_checksum(t) != SBN_0032_CHECKSUM ||
      memcmp(sbn_table_xyz(t), sbn_0032, sizeof sbn_0032) != 0) {
    fprintf(stderr, "check_c: header and %s differ\n", path);
    sbn_table_free(t);
    return 1;
  }
  sbn_table_free(t);
  printf("check_c: sbn_0032.h equals sbn_0032.bin (N=%d)\n", SBN_0032_N);
  return 0;
}
