/* A C renderer's view: the small table and the progressive one as header arrays, the same
 * tables through the C loader API, and both must agree bit for bit (points and checksum);
 * the progressive flag of the .bin and the header's _PROGRESSIVE agree. Valid C89.
 * usage: check_c DATA_DIR   (the directory holding the .bin files) */
#include <stdio.h>
#include <string.h>

#include <sbn/table_loader_c.h>

#include "sbn_0032.h"
#include "sbn_progressive_4096.h"

/* 1 if DIR/NAME loads and equals the header's array (N floats x 3) and checksum halves. */
static int same(const char* dir, const char* name, const float* xyz, unsigned n, unsigned long hi, unsigned long lo,
                unsigned flags) {
  char path[4096], why[256];
  sbn_table* t = NULL;
  int ok;
  if (strlen(dir) + strlen(name) + 2 > sizeof path) return 0;
  strcpy(path, dir); /* C89 has no snprintf; the length is checked above */
  strcat(path, "/");
  strcat(path, name);
  if (sbn_table_load(path, &t, why, sizeof why) != SBN_TABLE_OK) {
    fprintf(stderr, "check_c: %s: %s\n", path, why);
    return 0;
  }
  ok = sbn_table_n(t) == n && (unsigned long)(sbn_table_checksum(t) >> 32) == hi &&
       (unsigned long)(sbn_table_checksum(t) & 0xffffffffu) == lo && sbn_table_flags(t) == flags &&
       memcmp(sbn_table_xyz(t), xyz, 12 * (size_t)n) == 0;
  if (!ok) fprintf(stderr, "check_c: header and %s differ\n", path);
  sbn_table_free(t);
  return ok;
}

int main(int argc, char** argv) {
  float weight;
  if (argc != 2) {
    fprintf(stderr, "usage: check_c DATA_DIR\n");
    return 2;
  }
  if (!same(argv[1], "sbn_0032.bin", sbn_0032, SBN_0032_N, SBN_0032_CHECKSUM_HI, SBN_0032_CHECKSUM_LO, 0)) return 1;
  if (!same(argv[1], "sbn_progressive_4096.bin", sbn_progressive_4096, SBN_PROGRESSIVE_4096_N,
            SBN_PROGRESSIVE_4096_CHECKSUM_HI, SBN_PROGRESSIVE_4096_CHECKSUM_LO, SBN_TABLE_FLAG_PROGRESSIVE))
    return 1;
  /* A progressive prefix: the first K = 100 points, each of solid angle 4 pi / K. */
  weight = SBN_PROGRESSIVE_4096_WEIGHT(100);
  if (!SBN_PROGRESSIVE_4096_PROGRESSIVE || !SBN_PROGRESSIVE_4096_COUNT_OK(100) || SBN_PROGRESSIVE_4096_COUNT_OK(4097) ||
      weight < 0.1256f || weight > 0.1257f || SBN_PROGRESSIVE_4096_SAMPLE(99) != &sbn_progressive_4096[297]) {
    fprintf(stderr, "check_c: the progressive header's macros are wrong\n");
    return 1;
  }
  if (sbn_table_n(NULL) != 0 || sbn_table_xyz(NULL) != NULL) return 1; /* NULL-safe accessors */
  printf("check_c: sbn_0032.h and sbn_progressive_4096.h equal their .bin files (N=%d, %d)\n", SBN_0032_N,
         SBN_PROGRESSIVE_4096_N);
  return 0;
}
