/* test_rt_stats.c - the loop's duration statistics (targets/linux/rt_stats.h):
 * bins tile the range without gaps, a value lies in its own bin, the
 * percentile is within one bin width (<= 1/32) above the exact order
 * statistic, min / mean / max are exact; and the loop pacing of rt_loop.h
 * keeps an absolute period grid (no drift) in a short paced run, and asks
 * for a 1 ns timer slack when paced (not in fast mode). */
#include <stdint.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <time.h>

#include "../targets/linux/rt_loop.h"
#include "../targets/linux/rt_stats.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static void bins_tile_the_range(void)
{
    unsigned b;
    int ok = 1;
    PS_CHECK_EQ_INT((long long)ps_rt_stats_bin_lo(0), 0);
    for (b = 0; b + 1 < PS_RT_STATS_BINS; b++) {
        if (ps_rt_stats_bin_hi(b) != ps_rt_stats_bin_lo(b + 1) ||
            ps_rt_stats_bin_hi(b) <= ps_rt_stats_bin_lo(b)) {
            ok = 0;
        }
    }
    PS_CHECK(ok);
    PS_INFO("%d bins up to %.3g s", PS_RT_STATS_BINS,
            (double)ps_rt_stats_bin_hi(PS_RT_STATS_BINS - 1) * 1e-9);
}

static void values_land_in_their_bin(void)
{
    uint64_t v;
    int ok = 1;
    double worst = 0.0;
    for (v = 0; v < 5000000u; v = v < 200 ? v + 1 : v + v / 97 + 1) {
        unsigned b = ps_rt_stats_bin_of(v);
        double w = (double)(ps_rt_stats_bin_hi(b) - ps_rt_stats_bin_lo(b));
        if (v < ps_rt_stats_bin_lo(b) || v >= ps_rt_stats_bin_hi(b)) {
            ok = 0;
        }
        if (v >= 64 && w / (double)v > worst) {
            worst = w / (double)v;
        }
    }
    PS_CHECK(ok);
    PS_CHECK_LE(worst, 1.0 / 32.0);
    PS_CHECK_EQ_INT(ps_rt_stats_bin_of(UINT64_MAX), PS_RT_STATS_BINS - 1);
    PS_INFO("largest relative bin width %.4f", worst);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static void percentile_matches_sorted_data(void)
{
    enum { N = 20000 };
    static uint64_t v[N];
    static ps_rt_stats s;
    uint64_t x = 88172645463325252ull, sum = 0;
    size_t i;
    double qs[4] = {0.5, 0.9, 0.99, 1.0};
    int k;
    ps_rt_summary m;
    ps_rt_stats_reset(&s);
    m = ps_rt_stats_summary(&s);
    PS_CHECK_EQ_INT((long long)m.n, 0);
    PS_CHECK(ps_rt_stats_percentile(&s, 0.99) == 0.0);
    for (i = 0; i < N; i++) {
        /* xorshift64; a long-tailed latency-like distribution in 1 us..1 ms */
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        v[i] = 1000u + (x % 1000u) * (x % 1000u) / 1000u + ((x >> 20) % 97u == 0 ? 900000u : 0u);
        sum += v[i];
        ps_rt_stats_add(&s, v[i]);
    }
    qsort(v, N, sizeof v[0], cmp_u64);
    m = ps_rt_stats_summary(&s);
    PS_CHECK_EQ_INT((long long)m.n, N);
    PS_CHECK(m.min_ns == (double)v[0]);
    PS_CHECK(m.max_ns == (double)v[N - 1]);
    PS_CHECK_NEAR(m.mean_ns, (double)sum / N, 1e-9 * (double)sum / N);
    for (k = 0; k < 4; k++) {
        size_t rank = (size_t)(qs[k] * N + 0.999999); /* ceil, 1-based */
        double exact = (double)v[rank - 1];
        double got = ps_rt_stats_percentile(&s, qs[k]);
        PS_CHECK(got >= exact);
        PS_CHECK_LE(got, exact * (1.0 + 1.0 / 32.0) + 1.0);
        PS_INFO("q=%.2f exact %.0f ns, histogram %.0f ns", qs[k], exact, got);
    }
    PS_CHECK(m.p99_ns == ps_rt_stats_percentile(&s, 0.99));
}

/* 200 paced periods of 1 ms, one of them stalled for 150 ms: the deadline
 * grid is absolute (next += period), so after N periods the deadline is
 * exactly start + N * period whatever the sleeps' errors; the deadlines the
 * stall drops (skipped, more than PS_RT_MAX_BEHIND) are whole periods of the
 * same grid, so the end is start + (N + skipped) * period, checked on every
 * run; the latency statistics saw every period. No timing bound is asserted
 * (a shared machine): only the figures printed. */
/* The Timing frame's microsecond figures: rounded, and saturated rather
 * than wrapped for a wake-up more than 71.6 min late (a stopped process). */
static void microseconds_saturate_not_wrap(void)
{
    const int64_t top_ns = (int64_t)UINT32_MAX * 1000; /* 4294967295 us */
    PS_CHECK_EQ_INT(ps_rt_us_u32(-1), 0);
    PS_CHECK_EQ_INT(ps_rt_us_u32(INT64_MIN), 0);
    PS_CHECK_EQ_INT(ps_rt_us_u32(0), 0);
    PS_CHECK_EQ_INT(ps_rt_us_u32(499), 0);
    PS_CHECK_EQ_INT(ps_rt_us_u32(500), 1);
    PS_CHECK_EQ_INT(ps_rt_us_u32(8191499), 8191);
    PS_CHECK(ps_rt_us_u32(top_ns - 501) == UINT32_MAX - 1u);
    PS_CHECK(ps_rt_us_u32(top_ns - 500) == UINT32_MAX);
    PS_CHECK(ps_rt_us_u32(top_ns + 1000) == UINT32_MAX); /* was 0: 2^32 us wrapped */
    PS_CHECK(ps_rt_us_u32((int64_t)5000 * 1000000000) == UINT32_MAX); /* 83 min */
    PS_CHECK(ps_rt_us_u32(INT64_MAX) == UINT32_MAX); /* no overflow of ns + 500 */
    PS_INFO("83 min -> %u us (UINT32_MAX), 8.1915 ms -> %u us",
            (unsigned)ps_rt_us_u32((int64_t)5000 * 1000000000), (unsigned)ps_rt_us_u32(8191500));
}

static void loop_keeps_absolute_grid(void)
{
    static ps_rt_loop l;
    int i, rc = PS_OK;
    int64_t t0;
    ps_rt_summary lat;
    PS_CHECK_EQ_INT(ps_rt_loop_start(&l, 1000000, 0), PS_OK);
    t0 = ps_rt_now_ns();
    for (i = 0; i < 200 && rc == PS_OK; i++) {
        while ((rc = ps_rt_loop_wait(&l)) == PS_ERR_STATE) {
        }
        if (i == 100) {
            /* a 150-ms stall in one step: more than PS_RT_MAX_BEHIND periods */
            const struct timespec stall = {0, 150000000L};
            while (nanosleep(&stall, NULL) != 0) {
            }
        }
        ps_rt_loop_step_done(&l);
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    PS_CHECK_EQ_INT((long long)l.periods, 200);
    PS_CHECK(l.skipped >= 50);
    PS_CHECK_EQ_INT((long long)(l.next_ns - l.start_ns),
                    (200LL + (long long)l.skipped) * 1000000LL);
    PS_CHECK_EQ_INT((long long)l.latency.n, 200);
    PS_CHECK_EQ_INT((long long)l.compute.n, 200);
    lat = ps_rt_stats_summary(&l.latency);
    PS_CHECK(lat.min_ns >= 0.0);
    PS_CHECK(ps_rt_now_ns() - t0 >= 199LL * 1000000LL); /* it did wait */
    PS_INFO("200 periods of 1 ms: wake-up latency min %.1f mean %.1f p99 %.1f max %.1f us, "
            "overruns %llu, deadlines skipped %llu",
            lat.min_ns / 1e3, lat.mean_ns / 1e3, lat.p99_ns / 1e3, lat.max_ns / 1e3,
            (unsigned long long)l.overruns, (unsigned long long)l.skipped);
    PS_CHECK_EQ_INT(ps_rt_loop_start(&l, 5000, 0), PS_ERR_RANGE);
}

/* Fast mode at the longest period (10 s): a single paced wait would take
 * 10 s, so the 5-s bound on 1000 unpaced periods (microseconds of work)
 * holds on any machine load and still fails at the first wait. */
static void fast_mode_does_not_wait(void)
{
    static ps_rt_loop l;
    int i;
    int64_t t0 = ps_rt_now_ns();
    PS_CHECK_EQ_INT(ps_rt_loop_start(&l, 10000000000LL, 1), PS_OK);
    for (i = 0; i < 1000; i++) {
        PS_CHECK_EQ_INT(ps_rt_loop_wait(&l), PS_OK);
        ps_rt_loop_step_done(&l);
    }
    PS_CHECK_LE((double)(ps_rt_now_ns() - t0), 5e9);
    PS_CHECK_EQ_INT((long long)l.latency.n, 0);
    PS_CHECK_EQ_INT((long long)l.overruns, 0);
    PS_CHECK_EQ_INT((long long)l.compute.n, 1000);
}

static void paced_loop_asks_for_minimal_timer_slack(void)
{
    static ps_rt_loop l;
    long dflt;
    PS_CHECK_EQ_INT(prctl(PR_SET_TIMERSLACK, 0UL, 0UL, 0UL, 0UL), 0); /* 0: the default */
    dflt = (long)prctl(PR_GET_TIMERSLACK, 0UL, 0UL, 0UL, 0UL);
    PS_CHECK_EQ_INT(ps_rt_loop_start(&l, 1000000, 1), PS_OK);
    PS_CHECK_EQ_INT((long)prctl(PR_GET_TIMERSLACK, 0UL, 0UL, 0UL, 0UL), dflt);
    PS_CHECK_EQ_INT(ps_rt_loop_start(&l, 1000000, 0), PS_OK);
    PS_CHECK_EQ_INT((long)prctl(PR_GET_TIMERSLACK, 0UL, 0UL, 0UL, 0UL), 1);
    PS_INFO("timer slack: default %ld ns, paced loop 1 ns", dflt);
}

int main(void)
{
    PS_RUN(bins_tile_the_range);
    PS_RUN(values_land_in_their_bin);
    PS_RUN(percentile_matches_sorted_data);
    PS_RUN(microseconds_saturate_not_wrap);
    PS_RUN(loop_keeps_absolute_grid);
    PS_RUN(fast_mode_does_not_wait);
    PS_RUN(paced_loop_asks_for_minimal_timer_slack);
    return ps_test_summary("rt_stats");
}
