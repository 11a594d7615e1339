/*
 * pedalsim/ring.h - a fixed-size, lock-free single-producer/single-consumer
 * ring of equal-sized elements in caller-owned storage.
 *
 * What it is for
 *   Handing CAN frames between a driver's interrupt handler and the main
 *   loop (pedalsim/port.h), or any other one-writer/one-reader queue.
 *
 * Memory and time
 *   ps_ring holds pointers and two counters; the elements live in storage
 *   the caller provides (capacity * elem_size bytes). Push, pop and peek
 *   copy one element byte by byte: O(elem_size). Nothing is allocated.
 *
 * Concurrency contract
 *   Exactly one producer calls ps_ring_push() and exactly one consumer
 *   calls ps_ring_pop()/ps_ring_peek(); each may run in an interrupt handler
 *   that preempts the other. The producer writes the element, then publishes
 *   it by advancing `head`; the consumer reads the element, then frees the
 *   slot by advancing `tail`. Element bytes and both counters are accessed
 *   as volatile objects, which the compiler keeps in program order (C99
 *   5.1.2.3), and a single-core MCU (Cortex-M) observes its own accesses in
 *   order, so plain C99 is enough there. Two cores or a DMA engine sharing
 *   the ring need a hardware barrier between the two steps: define
 *   PS_RING_BARRIER() (default: nothing), e.g. as __DMB(), where src/ring.c
 *   is compiled (on the core's command line, e.g.
 *   -D'PS_RING_BARRIER()=__asm__ volatile("dmb" ::: "memory")'): the barrier
 *   sits in ring.c's push/pop/peek, so defining it only before including this
 *   header in application code changes nothing.
 *   ps_ring_count() is exact for the consumer and the producer, a snapshot
 *   for anybody else.
 *
 * Errors
 *   ps_ring_init: PS_ERR_ARG for NULL pointers or elem_size 0, PS_ERR_RANGE
 *   when capacity is not a power of two >= 2, PS_ERR_LENGTH when the storage
 *   is smaller than capacity * elem_size. push: PS_ERR_FULL (nothing
 *   written). pop/peek: PS_ERR_EMPTY (out untouched).
 */
#ifndef PEDALSIM_RING_H
#define PEDALSIM_RING_H

#include <stddef.h>

#ifndef PS_RING_BARRIER
#define PS_RING_BARRIER() ((void)0)
#endif

typedef struct {
    volatile unsigned char *storage;
    size_t elem_size;
    size_t mask;          /* capacity - 1                                   */
    volatile size_t head; /* elements pushed, written by the producer only */
    volatile size_t tail; /* elements popped, written by the consumer only */
} ps_ring;

int ps_ring_init(ps_ring *r, void *storage, size_t storage_bytes, size_t elem_size,
                 size_t capacity);

/* Copy elem (elem_size bytes) in. PS_OK, PS_ERR_FULL, PS_ERR_ARG (NULL). */
int ps_ring_push(ps_ring *r, const void *elem);

/* Copy the oldest element out and remove it. PS_OK, PS_ERR_EMPTY,
 * PS_ERR_ARG (NULL). */
int ps_ring_pop(ps_ring *r, void *elem);

/* Copy the oldest element out, leave it queued. PS_OK, PS_ERR_EMPTY,
 * PS_ERR_ARG (NULL). */
int ps_ring_peek(const ps_ring *r, void *elem);

/* Elements queued / free slots. */
size_t ps_ring_count(const ps_ring *r);
size_t ps_ring_space(const ps_ring *r);

/* Capacity (slots). */
size_t ps_ring_capacity(const ps_ring *r);

#endif /* PEDALSIM_RING_H */
