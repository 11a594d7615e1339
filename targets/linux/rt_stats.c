/* rt_stats.c - the fixed-memory duration statistics of rt_stats.h. */
#include "rt_stats.h"

#include <string.h>

#define SUB (1u << PS_RT_STATS_SUB_BITS) /* 32 bins per octave        */
#define LIN 64u                            /* values below: one bin each */

static unsigned msb64(uint64_t v)
{
    unsigned b = 0;
    while (v >>= 1) {
        b++;
    }
    return b;
}

void ps_rt_stats_reset(ps_rt_stats *s)
{
    memset(s, 0, sizeof *s);
    s->min_ns = UINT64_MAX;
}

/* Values below 64 have a bin each. From 64 on, v lies in octave
 * [2^m, 2^(m+1)) with m >= 6; shift e = m - 5 keeps 6 significant bits
 * (v >> e in [32, 63]) and the bin is 64 + (e - 1) * 32 + (v >> e) - 32. */
unsigned ps_rt_stats_bin_of(uint64_t ns)
{
    unsigned e;
    unsigned idx;
    if (ns < LIN) {
        return (unsigned)ns;
    }
    e = msb64(ns) - PS_RT_STATS_SUB_BITS;
    if (e > PS_RT_STATS_MAX_SHIFT) {
        return PS_RT_STATS_BINS - 1;
    }
    idx = LIN + (e - 1u) * SUB + (unsigned)(ns >> e) - SUB;
    return idx;
}

uint64_t ps_rt_stats_bin_lo(unsigned bin)
{
    unsigned e, k;
    if (bin < LIN) {
        return bin;
    }
    e = (bin - LIN) / SUB + 1u;
    k = (bin - LIN) % SUB + SUB;
    return (uint64_t)k << e;
}

uint64_t ps_rt_stats_bin_hi(unsigned bin)
{
    unsigned e;
    if (bin < LIN) {
        return (uint64_t)bin + 1u;
    }
    e = (bin - LIN) / SUB + 1u;
    return ps_rt_stats_bin_lo(bin) + ((uint64_t)1 << e);
}

void ps_rt_stats_add(ps_rt_stats *s, uint64_t ns)
{
    s->n++;
    s->sum_ns += ns;
    if (ns < s->min_ns) {
        s->min_ns = ns;
    }
    if (ns > s->max_ns) {
        s->max_ns = ns;
    }
    s->bin[ps_rt_stats_bin_of(ns)]++;
}

double ps_rt_stats_percentile(const ps_rt_stats *s, double q)
{
    uint64_t need, acc = 0;
    unsigned b;
    double hi;
    if (s->n == 0) {
        return 0.0;
    }
    if (q > 1.0) {
        q = 1.0;
    }
    /* rank of the quantile, 1-based: ceil(q * n), at least 1 */
    need = (uint64_t)(q * (double)s->n);
    if ((double)need < q * (double)s->n) {
        need++;
    }
    if (need < 1) {
        need = 1;
    }
    for (b = 0; b < PS_RT_STATS_BINS; b++) {
        acc += s->bin[b];
        if (acc >= need) {
            break;
        }
    }
    if (b >= PS_RT_STATS_BINS) {
        b = PS_RT_STATS_BINS - 1;
    }
    hi = (double)ps_rt_stats_bin_hi(b);
    if (hi > (double)s->max_ns) {
        hi = (double)s->max_ns;
    }
    return hi;
}

ps_rt_summary ps_rt_stats_summary(const ps_rt_stats *s)
{
    ps_rt_summary r;
    memset(&r, 0, sizeof r);
    if (s->n == 0) {
        return r;
    }
    r.n = s->n;
    r.min_ns = (double)s->min_ns;
    r.max_ns = (double)s->max_ns;
    r.mean_ns = (double)s->sum_ns / (double)s->n;
    r.p99_ns = ps_rt_stats_percentile(s, 0.99);
    return r;
}

uint32_t ps_rt_us_u32(int64_t ns)
{
    if (ns <= 0) {
        return 0u;
    }
    if (ns >= (int64_t)UINT32_MAX * 1000 - 500) {
        return UINT32_MAX; /* also keeps ns + 500 below from overflowing */
    }
    return (uint32_t)((ns + 500) / 1000);
}
