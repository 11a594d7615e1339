/*
 * rt_stats.h - min / mean / p99 / max of a stream of durations, in fixed
 * memory, for the real-time loop (targets/linux).
 *
 * What it does
 *   Records durations in nanoseconds (wake-up latency, step compute time)
 *   without allocating: exact count, sum, min and max, plus a log-linear
 *   histogram from which any percentile is read. Bins are exact below 64 ns,
 *   then 32 bins per power of two (relative bin width 1/32, about 3 %), up to
 *   2^41 ns (about 36 min); larger values land in the last bin (max stays
 *   exact). A percentile is reported as the upper edge of the bin holding it,
 *   so it is never below the true value and at most 1/32 (3.1 %) above it.
 *
 * Memory and time
 *   sizeof(ps_rt_stats) is about 9.5 KiB (PS_RT_STATS_BINS uint64 counts),
 *   caller-owned. ps_rt_stats_add is O(1) with no system call and no branch
 *   on the history (safe inside the loop); ps_rt_stats_percentile is
 *   O(PS_RT_STATS_BINS). One writer; read it when the writer is idle or
 *   accept a torn snapshot.
 */
#ifndef PS_RT_STATS_H
#define PS_RT_STATS_H

#include <stdint.h>

#define PS_RT_STATS_SUB_BITS 5                       /* 32 bins per octave   */
#define PS_RT_STATS_MAX_SHIFT 35                     /* up to 2^41 ns        */
#define PS_RT_STATS_BINS (64 + PS_RT_STATS_MAX_SHIFT * 32)

typedef struct {
    uint64_t n;
    uint64_t sum_ns;
    uint64_t min_ns; /* UINT64_MAX while n == 0 */
    uint64_t max_ns;
    uint64_t bin[PS_RT_STATS_BINS];
} ps_rt_stats;

/* A summary of a ps_rt_stats, in nanoseconds (all 0 when n == 0). */
typedef struct {
    uint64_t n;
    double min_ns, mean_ns, p99_ns, max_ns;
} ps_rt_summary;

void ps_rt_stats_reset(ps_rt_stats *s);

/* Records one duration (ns). Negative durations are not representable: the
 * caller passes max(0, value). */
void ps_rt_stats_add(ps_rt_stats *s, uint64_t ns);

/* Upper edge (ns) of the bin holding the q-quantile (0 < q <= 1), clamped to
 * max_ns; 0 when empty. */
double ps_rt_stats_percentile(const ps_rt_stats *s, double q);

/* n, min, mean, p99 and max. */
ps_rt_summary ps_rt_stats_summary(const ps_rt_stats *s);

/* A duration for a 32-bit microsecond field (the CAN Timing figures):
 * ns rounded to the nearest us; 0 for ns <= 0; UINT32_MAX (about 71.6 min)
 * for every duration that rounds to it or beyond, never wrapped modulo
 * 2^32. */
uint32_t ps_rt_us_u32(int64_t ns);

/* Bin index of a value and the bin's [lo, hi) edges: exposed for tests. */
unsigned ps_rt_stats_bin_of(uint64_t ns);
uint64_t ps_rt_stats_bin_lo(unsigned bin);
uint64_t ps_rt_stats_bin_hi(unsigned bin);

#endif /* PS_RT_STATS_H */
