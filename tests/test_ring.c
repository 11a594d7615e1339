/*
 * test_ring.c - pedalsim/ring.h: argument checks, FIFO order, full/empty,
 * the counters' wrap past SIZE_MAX, peek, and a producer thread against a
 * consumer thread (single-producer/single-consumer contract) checking that
 * every element arrives once, intact and in order.
 */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/ring.h"
#include "ps_test.h"

typedef struct {
    uint64_t seq;
    uint32_t check;
    uint8_t pad[5];
} elem;

static uint32_t check_of(uint64_t seq)
{
    return (uint32_t)(seq * 2654435761u) ^ 0xA5A5A5A5u;
}

static void test_init_errors(void)
{
    ps_ring r;
    elem store[8];
    PS_CHECK_EQ_INT(ps_ring_init(NULL, store, sizeof store, sizeof store[0], 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_ring_init(&r, NULL, sizeof store, sizeof store[0], 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, 0, 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 6), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 1), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 16), PS_ERR_LENGTH);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store - 1, sizeof store[0], 8), PS_ERR_LENGTH);
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 8), PS_OK);
    PS_CHECK_EQ_INT(ps_ring_capacity(&r), 8);
    {
        /* NULL at the API boundary: PS_ERR_ARG, nothing queued or removed */
        elem e;
        memset(&e, 0, sizeof e);
        PS_CHECK_EQ_INT(ps_ring_push(NULL, &e), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_ring_push(&r, NULL), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_ring_count(&r), 0);
        PS_CHECK_EQ_INT(ps_ring_push(&r, &e), PS_OK);
        PS_CHECK_EQ_INT(ps_ring_pop(&r, NULL), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_ring_peek(&r, NULL), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_ring_pop(NULL, &e), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_ring_count(&r), 1);
    }
}

static void test_fifo_full_empty(void)
{
    ps_ring r;
    elem store[4];
    elem e;
    uint64_t i;
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 4), PS_OK);
    PS_CHECK_EQ_INT(ps_ring_pop(&r, &e), PS_ERR_EMPTY);
    PS_CHECK_EQ_INT(ps_ring_peek(&r, &e), PS_ERR_EMPTY);
    for (i = 0; i < 4; i++) {
        elem in = {i, check_of(i), {0}};
        PS_CHECK_EQ_INT(ps_ring_push(&r, &in), PS_OK);
    }
    {
        elem in = {99, 0, {0}};
        PS_CHECK_EQ_INT(ps_ring_push(&r, &in), PS_ERR_FULL);
    }
    PS_CHECK_EQ_INT(ps_ring_count(&r), 4);
    PS_CHECK_EQ_INT(ps_ring_space(&r), 0);
    PS_CHECK_EQ_INT(ps_ring_peek(&r, &e), PS_OK);
    PS_CHECK_EQ_INT(e.seq, 0);
    for (i = 0; i < 4; i++) {
        PS_CHECK_EQ_INT(ps_ring_pop(&r, &e), PS_OK);
        PS_CHECK_EQ_INT(e.seq, i);
        PS_CHECK(e.check == check_of(i));
    }
    PS_CHECK_EQ_INT(ps_ring_pop(&r, &e), PS_ERR_EMPTY);
    PS_CHECK_EQ_INT(ps_ring_count(&r), 0);
}

/* Start both counters just below SIZE_MAX: order and fill level stay right
 * across the wrap. */
static void test_counter_wrap(void)
{
    ps_ring r;
    elem store[8];
    elem e;
    uint64_t i;
    uint64_t next_out = 0;
    int ok = 1;
    PS_CHECK_EQ_INT(ps_ring_init(&r, store, sizeof store, sizeof store[0], 8), PS_OK);
    r.head = SIZE_MAX - 5u;
    r.tail = SIZE_MAX - 5u;
    for (i = 0; i < 40; i++) {
        elem in = {i, check_of(i), {0}};
        ok = ok && ps_ring_push(&r, &in) == PS_OK;
        if (i % 3 != 0) {
            ok = ok && ps_ring_pop(&r, &e) == PS_OK && e.seq == next_out;
            next_out++;
        }
        ok = ok && ps_ring_count(&r) <= 8u;
        if (ps_ring_count(&r) == 8u) {
            while (ps_ring_pop(&r, &e) == PS_OK) {
                ok = ok && e.seq == next_out;
                next_out++;
            }
        }
    }
    while (ps_ring_pop(&r, &e) == PS_OK) {
        ok = ok && e.seq == next_out;
        next_out++;
    }
    PS_CHECK(ok);
    PS_CHECK_EQ_INT(next_out, 40);
    PS_CHECK(r.head < 100u); /* it did wrap */
}

#define STRESS_CAP 16u
static ps_ring stress_ring;
static elem stress_store[STRESS_CAP];
static uint64_t stress_n;

static void *producer(void *arg)
{
    uint64_t i = 0;
    (void)arg;
    while (i < stress_n) {
        elem in;
        memset(&in, 0, sizeof in);
        in.seq = i;
        in.check = check_of(i);
        if (ps_ring_push(&stress_ring, &in) == PS_OK) {
            i++;
        }
    }
    return NULL;
}

static void test_two_threads(void)
{
    pthread_t t;
    uint64_t next = 0;
    uint64_t bad = 0;
    uint64_t empty_polls = 0;
    const char *san = getenv("PS_SANITIZE");
    stress_n = (san != NULL && strcmp(san, "1") == 0) ? 100000u : 1000000u;
    PS_CHECK_EQ_INT(ps_ring_init(&stress_ring, stress_store, sizeof stress_store,
                                 sizeof stress_store[0], STRESS_CAP),
                    PS_OK);
    PS_CHECK_EQ_INT(pthread_create(&t, NULL, producer, NULL), 0);
    while (next < stress_n) {
        elem e;
        if (ps_ring_pop(&stress_ring, &e) == PS_OK) {
            bad += (e.seq != next || e.check != check_of(next)) ? 1u : 0u;
            next++;
        } else {
            empty_polls++;
        }
    }
    PS_CHECK_EQ_INT(pthread_join(t, NULL), 0);
    PS_INFO("%llu elements through a %u-slot ring between two threads, %llu out of order or "
            "corrupted, %llu empty polls",
            (unsigned long long)stress_n, STRESS_CAP, (unsigned long long)bad,
            (unsigned long long)empty_polls);
    PS_CHECK(bad == 0);
    PS_CHECK_EQ_INT(ps_ring_count(&stress_ring), 0);
}

int main(void)
{
    PS_RUN(test_init_errors);
    PS_RUN(test_fifo_full_empty);
    PS_RUN(test_counter_wrap);
    PS_RUN(test_two_threads);
    return ps_test_summary("ring");
}
