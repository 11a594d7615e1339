/* ring.c - the single-producer/single-consumer ring of pedalsim/ring.h.
 * head and tail count elements since init and wrap modulo SIZE_MAX + 1;
 * with a power-of-two capacity, head - tail is the fill level and
 * index & mask the slot, across the wrap. */
#include "pedalsim/ring.h"

#include "pedalsim/error.h"

static void copy_in(volatile unsigned char *dst, const unsigned char *src, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        dst[i] = src[i];
    }
}

static void copy_out(unsigned char *dst, const volatile unsigned char *src, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        dst[i] = src[i];
    }
}

int ps_ring_init(ps_ring *r, void *storage, size_t storage_bytes, size_t elem_size,
                 size_t capacity)
{
    if (r == NULL || storage == NULL || elem_size == 0u) {
        return PS_ERR_ARG;
    }
    if (capacity < 2u || (capacity & (capacity - 1u)) != 0u) {
        return PS_ERR_RANGE;
    }
    if (capacity > storage_bytes / elem_size) {
        return PS_ERR_LENGTH;
    }
    r->storage = (volatile unsigned char *)storage;
    r->elem_size = elem_size;
    r->mask = capacity - 1u;
    r->head = 0u;
    r->tail = 0u;
    return PS_OK;
}

size_t ps_ring_count(const ps_ring *r)
{
    return r->head - r->tail;
}

size_t ps_ring_capacity(const ps_ring *r)
{
    return r->mask + 1u;
}

size_t ps_ring_space(const ps_ring *r)
{
    return ps_ring_capacity(r) - ps_ring_count(r);
}

int ps_ring_push(ps_ring *r, const void *elem)
{
    size_t head;
    if (r == NULL || elem == NULL) {
        return PS_ERR_ARG;
    }
    head = r->head;
    if (head - r->tail > r->mask) {
        return PS_ERR_FULL;
    }
    copy_in(r->storage + (head & r->mask) * r->elem_size, (const unsigned char *)elem,
            r->elem_size);
    PS_RING_BARRIER(); /* element written before it is published */
    r->head = head + 1u;
    return PS_OK;
}

int ps_ring_peek(const ps_ring *r, void *elem)
{
    size_t tail;
    if (r == NULL || elem == NULL) {
        return PS_ERR_ARG;
    }
    tail = r->tail;
    if (r->head == tail) {
        return PS_ERR_EMPTY;
    }
    PS_RING_BARRIER(); /* head read before the element it publishes */
    copy_out((unsigned char *)elem, r->storage + (tail & r->mask) * r->elem_size, r->elem_size);
    return PS_OK;
}

int ps_ring_pop(ps_ring *r, void *elem)
{
    const int rc = ps_ring_peek(r, elem);
    if (rc != PS_OK) {
        return rc;
    }
    PS_RING_BARRIER(); /* element read before its slot is freed */
    r->tail = r->tail + 1u;
    return PS_OK;
}
