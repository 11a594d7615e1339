/*
 * optimize_pool.h - a fixed pool of worker threads that evaluates the
 * candidates of one generation in parallel (targets/linux).
 *
 * The caller hands a batch of `count` independent jobs (a function and an
 * index range) to ps_pool_run, which returns when every job is done. Each
 * job writes only its own result slot, so the results do not depend on the
 * number of threads or on scheduling: the caller reduces them afterwards in
 * index order (the optimiser's determinism rests on this). The calling
 * thread works too, so n_threads = 1 runs everything inline with no thread
 * created.
 *
 * Memory and time
 *   n_threads - 1 POSIX threads (default stack) created by ps_pool_init and
 *   joined by ps_pool_free; per batch one mutex/condition round trip per
 *   job. Jobs are taken in index order by whichever thread is free.
 *   One pool is driven from one thread.
 *
 * Signals
 *   The helpers block every signal, so a SIGINT / SIGTERM handler runs on
 *   the thread that drives the pool (an interrupt flag it sets is polled
 *   by that thread only: before each job it takes, see ps_pool_run).
 */
#ifndef PS_OPTIMIZE_POOL_H
#define PS_OPTIMIZE_POOL_H

#include <pthread.h>
#include <signal.h>
#include <stddef.h>

#define PS_POOL_MAX_THREADS 64

typedef void (*ps_pool_fn)(void *ctx, size_t index);

typedef struct {
    pthread_t th[PS_POOL_MAX_THREADS];
    int n_threads;           /* including the caller                */
    int n_started;           /* helper threads running              */
    pthread_mutex_t mu;
    pthread_cond_t work_cv, done_cv;
    ps_pool_fn fn;
    void *ctx;
    size_t next, count, done;
    unsigned long batch;     /* increments per ps_pool_run          */
    int quit;
} ps_pool;

/* Starts n_threads - 1 helpers (n_threads in 1..PS_POOL_MAX_THREADS).
 * Returns -1 for a bad count. Otherwise 0, also when a thread could not
 * be created (a process or memory limit): the pool then runs with the
 * helpers it got, and pool->n_threads (the caller plus the helpers
 * started, 1..n_threads) is what the caller must report, not the count
 * asked for. */
int ps_pool_init(ps_pool *pool, int n_threads);

/* Runs fn(ctx, i) for i = 0 .. count - 1 and waits for all of them;
 * returns count. With a stop flag (NULL: none), the calling thread reads it
 * before each job it takes; once it is set no job is started any more, the
 * jobs under way finish, and the return is the number that ran: the jobs
 * 0 .. ran - 1, each complete (jobs are taken in index order). A job in
 * progress is not cut, and while the calling thread runs one the helpers
 * go on taking jobs: a stop waits for about two jobs' time at most. */
size_t ps_pool_run(ps_pool *pool, ps_pool_fn fn, void *ctx, size_t count,
                   const volatile sig_atomic_t *stop);

/* Stops and joins the helpers. */
void ps_pool_free(ps_pool *pool);

#endif /* PS_OPTIMIZE_POOL_H */
