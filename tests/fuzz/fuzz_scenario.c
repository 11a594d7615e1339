/* fuzz_scenario.c - libFuzzer target: ps_scn_parse (targets/linux/
 * scenario_file.h) on arbitrary bytes, NUL-terminated. Either PS_OK with
 * events in time order, or an error with a one-line message. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "scenario_file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static ps_scn s;
    char err[PS_SCN_ERR_MAX];
    char *text = malloc(size + 1u);
    int rc;
    if (text == NULL) {
        return 0;
    }
    memcpy(text, data, size);
    text[size] = '\0';
    err[0] = '\0';
    rc = ps_scn_parse(&s, "fuzz.scn", text, err, sizeof err);
    if (rc == PS_OK) {
        size_t i;
        if (s.n > PS_SCN_MAX_EVENTS) {
            abort();
        }
        for (i = 1; i < s.n; i++) {
            if (s.ev[i].t_s < s.ev[i - 1].t_s) {
                abort(); /* time went backwards */
            }
        }
    } else if (err[0] == '\0' || strchr(err, '\n') != NULL) {
        abort();
    }
    free(text);
    return 0;
}
