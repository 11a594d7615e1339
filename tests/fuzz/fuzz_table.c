/* fuzz_table.c - libFuzzer target: ps_table_file_load (targets/linux/
 * table_io.h) on arbitrary bytes, written to a file first (the loader reads
 * files). A table it accepts passes the core's ps_table_check; a refusal
 * says "path:line: what" on one line and leaves no columns allocated. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pedalsim/error.h"
#include "pedalsim/table.h"
#include "table_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char path[64];
    static ps_table_file tf;
    char msg[8192];
    FILE *f;
    if (path[0] == '\0') {
        snprintf(path, sizeof path, "/tmp/ps-fuzz-table-%ld.csv", (long)getpid());
    }
    f = fopen(path, "wb");
    if (f == NULL) {
        abort();
    }
    if (size > 0 && fwrite(data, 1, size, f) != size) {
        abort();
    }
    if (fclose(f) != 0) {
        abort();
    }
    msg[0] = '\0';
    if (ps_table_file_load(path, &tf, msg, sizeof msg) == PS_OK) {
        ps_table t;
        ps_table_file_view(&tf, &t);
        if (ps_table_check(&t) != PS_OK) {
            abort(); /* loaded a table the core refuses */
        }
        ps_table_file_free(&tf);
    } else if (msg[0] == '\0' || strchr(msg, '\n') != NULL || tf.t_s != NULL ||
               strncmp(msg, path, strlen(path)) != 0) {
        abort();
    }
    return 0;
}
