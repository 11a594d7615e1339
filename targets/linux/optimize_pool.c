/*
 * optimize_pool.c - worker pool for parallel candidate evaluation (contract
 * in optimize_pool.h).
 */
#include "optimize_pool.h"

#include <signal.h>
#include <string.h>

/* Takes and runs jobs of the current batch until none is left; called with
 * the mutex held, returns with it held. The calling thread of ps_pool_run
 * passes its stop flag (the helpers NULL): once it is set, the jobs not yet
 * taken are dropped (the batch's count becomes the number taken). */
static void drain(ps_pool *pool, const volatile sig_atomic_t *stop)
{
    while (pool->next < pool->count) {
        size_t i;
        if (stop != NULL && *stop) {
            pool->count = pool->next;
            break;
        }
        i = pool->next++;
        const ps_pool_fn fn = pool->fn;
        void *ctx = pool->ctx;
        pthread_mutex_unlock(&pool->mu);
        fn(ctx, i);
        pthread_mutex_lock(&pool->mu);
        pool->done++;
        if (pool->done == pool->count) {
            pthread_cond_broadcast(&pool->done_cv);
        }
    }
}

static void *helper(void *arg)
{
    ps_pool *pool = (ps_pool *)arg;
    unsigned long seen = 0;
    pthread_mutex_lock(&pool->mu);
    for (;;) {
        while (!pool->quit && pool->batch == seen) {
            pthread_cond_wait(&pool->work_cv, &pool->mu);
        }
        if (pool->quit) {
            break;
        }
        seen = pool->batch;
        drain(pool, NULL);
    }
    pthread_mutex_unlock(&pool->mu);
    return NULL;
}

int ps_pool_init(ps_pool *pool, int n_threads)
{
    sigset_t all, old;
    int i;
    memset(pool, 0, sizeof *pool);
    if (n_threads < 1 || n_threads > PS_POOL_MAX_THREADS) {
        return -1;
    }
    pthread_mutex_init(&pool->mu, NULL);
    pthread_cond_init(&pool->work_cv, NULL);
    pthread_cond_init(&pool->done_cv, NULL);
    pool->n_threads = 1;
    /* The helpers block every signal (they inherit the mask at creation),
     * so SIGINT / SIGTERM are handled on the calling thread, which polls
     * the handler's flag: a volatile sig_atomic_t is safe only between a
     * handler and the thread it interrupted. */
    (void)sigfillset(&all);
    (void)pthread_sigmask(SIG_SETMASK, &all, &old);
    for (i = 1; i < n_threads; i++) {
        if (pthread_create(&pool->th[pool->n_started], NULL, helper, pool) != 0) {
            break;
        }
        pool->n_started++;
        pool->n_threads++;
    }
    (void)pthread_sigmask(SIG_SETMASK, &old, NULL);
    return 0;
}

size_t ps_pool_run(ps_pool *pool, ps_pool_fn fn, void *ctx, size_t count,
                   const volatile sig_atomic_t *stop)
{
    size_t ran;
    pthread_mutex_lock(&pool->mu);
    pool->fn = fn;
    pool->ctx = ctx;
    pool->next = 0;
    pool->count = count;
    pool->done = 0;
    pool->batch++;
    pthread_cond_broadcast(&pool->work_cv);
    drain(pool, stop);
    while (pool->done < pool->count) {
        pthread_cond_wait(&pool->done_cv, &pool->mu);
    }
    ran = pool->count;
    pthread_mutex_unlock(&pool->mu);
    return ran;
}

void ps_pool_free(ps_pool *pool)
{
    int i;
    pthread_mutex_lock(&pool->mu);
    pool->quit = 1;
    pthread_cond_broadcast(&pool->work_cv);
    pthread_mutex_unlock(&pool->mu);
    for (i = 0; i < pool->n_started; i++) {
        pthread_join(pool->th[i], NULL);
    }
    pthread_cond_destroy(&pool->work_cv);
    pthread_cond_destroy(&pool->done_cv);
    pthread_mutex_destroy(&pool->mu);
    pool->n_started = 0;
}
