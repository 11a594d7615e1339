/*
 * table_hash.c - FNV-1a fingerprint of a parameter set (pedalsim/table.h,
 * "Parameter hash"). FNV-1a 64: offset basis 0xcbf29ce484222325, prime
 * 0x100000001b3 (Fowler, Noll and Vo; IETF draft-eastlake-fnv).
 */
#include "pedalsim/table.h"

#define FNV_OFFSET UINT64_C(0xcbf29ce484222325)
#define FNV_PRIME UINT64_C(0x100000001b3)

static uint64_t fnv_byte(uint64_t h, uint8_t b)
{
    return (h ^ (uint64_t)b) * FNV_PRIME;
}

uint64_t ps_table_params_hash(const ps_params *p, ps_model_kind model)
{
    uint64_t h = FNV_OFFSET;
    const size_t n = ps_params_count();
    size_t i;
    for (i = 0; i < n; i++) {
        const ps_param_desc *d = ps_params_desc_at(i);
        const char *s = d->name;
        union {
            double d;
            uint64_t u;
        } v;
        int k;
        if (!ps_params_acts_on(d, (int)model) || ps_params_is_pattern(d)) {
            continue;
        }
        v.d = ps_params_get(p, d) + 0.0; /* -0 + 0 = +0: -0 and +0 hash alike */
        while (*s != '\0') {
            h = fnv_byte(h, (uint8_t)*s);
            s++;
        }
        h = fnv_byte(h, 0u);
        for (k = 0; k < 8; k++) {
            h = fnv_byte(h, (uint8_t)(v.u >> (8 * k)));
        }
    }
    return h;
}
