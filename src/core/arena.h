/*
 * core/arena.h - the one carver of caller buffers; internal.
 *
 * Every module that lays arrays over a caller's buffer (the grid, the front,
 * IMO-ABC, NSGA-II, MO-PSO, BOA*) takes them from an imoabc_arena_t:
 *
 *   imoabc_arena_t a;
 *   imoabc_arena_init(&a, buf, len);        -- buf NULL: a sizing pass
 *   x->cells = imoabc_arena_take(&a, n, sizeof *x->cells, IMOABC_ALIGN);
 *   ...
 *   if (imoabc_arena_failed(&a)) return IMOABC_ERR_NOMEM;
 *
 * A module's _size runs the same carving code over a NULL buffer, so the
 * size and the carve cannot drift apart.
 *
 * Alignment: the first take starts at the first IMOABC_ALIGN boundary in
 * the buffer, every later one at a multiple of its own alignment from
 * there, so the layout does not depend on where the buffer lies; only the
 * lead-in does, 0 to IMOABC_ALIGN - 1 bytes. The arena always keeps room
 * for the worst lead-in, IMOABC_ALIGN - 1 bytes (a buffer that starts one
 * byte past a boundary), and so does the count of a sizing pass: whether a
 * buffer is big enough does not depend on its alignment, a buffer of the
 * counted size always works and one byte less never does, and at the
 * worst alignment the takes end on its last byte.
 *
 * Bounds: a take checks count * elem_size for overflow and the bytes left
 * before it forms any pointer (offsets are size_t); on failure it returns
 * NULL and the arena stays failed, so a carver checks once at the end.
 * In a sizing pass every take returns NULL: only the count matters.
 */
#ifndef IMOABC_CORE_ARENA_H
#define IMOABC_CORE_ARENA_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    unsigned char *base; /* the caller's buffer; NULL in a sizing pass */
    size_t size;         /* its bytes (SIZE_MAX in a sizing pass) */
    size_t lead;         /* bytes from base to its first IMOABC_ALIGN boundary */
    size_t rel;          /* bytes from that boundary to the end of the last take */
    int32_t failed;      /* 1 once a take did not fit or was malformed */
} imoabc_arena_t;

/* An arena over buf (len bytes); buf NULL starts a sizing pass. */
void imoabc_arena_init(imoabc_arena_t *a, void *buf, size_t len);

/* count elements of elem_size bytes at an offset from the first boundary
 * that is a multiple of align (a power of two, at most IMOABC_ALIGN).
 * Returns NULL, and fails the arena, when they do not fit, when the
 * product overflows or align is malformed; NULL also in a sizing pass. */
void *imoabc_arena_take(imoabc_arena_t *a, size_t count, size_t elem_size, size_t align);

/* 1 when some take has failed. */
int32_t imoabc_arena_failed(const imoabc_arena_t *a);

/* Bytes a buffer needs for the takes so far: the worst lead-in and the
 * takes; 0 when a take failed. */
size_t imoabc_arena_used(const imoabc_arena_t *a);

#endif /* IMOABC_CORE_ARENA_H */
