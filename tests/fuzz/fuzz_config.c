/* fuzz_config.c - libFuzzer target: ps_config_parse (targets/linux/config.h)
 * on arbitrary bytes. A parse either succeeds with parameters that pass
 * ps_params_check, or fails leaving the parameters exactly as they were and
 * a one-line message. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "pedalsim/error.h"
#include "pedalsim/params.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static ps_params p, before;
    char msg[PS_CONFIG_MSG_MAX];
    size_t bad = 0;
    ps_params_default(&p);
    before = p;
    msg[0] = '\0';
    if (ps_config_parse((const char *)data, size, "fuzz.cfg", &p, msg, sizeof msg) == 0) {
        if (ps_params_check(&p, &bad) != PS_OK) {
            abort(); /* accepted parameters the model refuses */
        }
    } else {
        if (memcmp(&p, &before, sizeof p) != 0 || msg[0] == '\0' ||
            strchr(msg, '\n') != NULL) {
            abort(); /* changed on error, or no message / not one line */
        }
    }
    return 0;
}
