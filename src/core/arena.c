/* arena.c - the one carver of caller buffers (see core/arena.h). */
#include "core/arena.h"

#include "core/internal.h"

/* The lead-in a buffer one byte past an IMOABC_ALIGN boundary needs. */
#define WORST_LEAD ((size_t)(IMOABC_ALIGN - 1u))

void imoabc_arena_init(imoabc_arena_t *a, void *buf, size_t len)
{
    uintptr_t mis = (uintptr_t)buf & (uintptr_t)(IMOABC_ALIGN - 1u);

    a->base = (unsigned char *)buf;
    a->lead = mis == 0u ? 0u : (size_t)(IMOABC_ALIGN - mis);
    a->size = buf == NULL ? SIZE_MAX : len;
    a->rel = 0;
    a->failed = a->size < WORST_LEAD;
}

void *imoabc_arena_take(imoabc_arena_t *a, size_t count, size_t elem_size, size_t align)
{
    size_t bytes, off, room;

    if (a->failed) {
        return NULL;
    }
    if (align == 0u || align > IMOABC_ALIGN || (align & (align - 1u)) != 0u ||
        (elem_size != 0u && count > SIZE_MAX / elem_size)) {
        a->failed = 1;
        return NULL;
    }
    bytes = count * elem_size;
    /* Bytes after the worst lead-in. rel <= room <= SIZE_MAX - WORST_LEAD
     * and align - 1 <= WORST_LEAD, so the rounding cannot wrap. */
    room = a->size - WORST_LEAD;
    off = (a->rel + (align - 1u)) & ~(align - 1u);
    if (off > room || bytes > room - off) {
        a->failed = 1;
        return NULL;
    }
    a->rel = off + bytes;
    return a->base == NULL ? NULL : (void *)(a->base + a->lead + off);
}

int32_t imoabc_arena_failed(const imoabc_arena_t *a)
{
    return a->failed;
}

size_t imoabc_arena_used(const imoabc_arena_t *a)
{
    return a->failed ? 0u : WORST_LEAD + a->rel;
}
