/* fuzz_candump.c - libFuzzer target: ps_candump_parse (hil/trainer/
 * candump_line.h) on one arbitrary line. A line it accepts is formatted back
 * and parsed again to the same timestamp, interface and frame. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "candump_line.h"
#include "pedalsim/error.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *line = malloc(size + 1u);
    char iface[32], iface2[32], buf[256];
    const char *why = NULL;
    uint64_t t = 0, t2 = 0;
    ps_can_frame f, f2;
    if (line == NULL) {
        return 0;
    }
    memcpy(line, data, size);
    line[size] = '\0';
    memset(&f, 0, sizeof f);
    memset(&f2, 0, sizeof f2);
    if (ps_candump_parse(line, &t, iface, sizeof iface, &f, &why) == PS_OK) {
        ps_candump_format(buf, sizeof buf, t, iface, &f);
        if (ps_candump_parse(buf, &t2, iface2, sizeof iface2, &f2, &why) != PS_OK || t2 != t ||
            strcmp(iface, iface2) != 0 || f2.id != f.id || f2.len != f.len ||
            memcmp(f2.data, f.data, f.len) != 0) {
            abort(); /* does not round-trip */
        }
    } else if (why == NULL || why[0] == '\0') {
        abort();
    }
    free(line);
    return 0;
}
