// A second translation unit including every table, so the program must link with the
// headers included twice.
#include "sbn_tables.h"

const sbn_table_entry* list_from_other_unit() { return sbn_tables_list; }
