/*
 * imoabc/archive.h - a bounded archive of mutually non-dominated paths.
 *
 * The archive keeps only feasible, evaluated paths that no other member
 * dominates. Paths with objectives equal to a member's (within 1e-9
 * relative) are rejected as duplicates. When an insertion would exceed the
 * capacity, the member with the smallest crowding distance (NSGA-II
 * crowding in objective space) is dropped; the two extreme members
 * (shortest, safest) are never dropped.
 *
 * Memory: the caller provides the slot storage (capacity paths) and keeps it
 * alive as long as the archive. Members are stored in slots[0..count).
 */
#ifndef IMOABC_ARCHIVE_H
#define IMOABC_ARCHIVE_H

#include <stdint.h>

#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    imoabc_path_t *slots;  /* caller storage, capacity + 1 paths */
    int32_t capacity;      /* maximum members */
    int32_t count;         /* current members, in slots[0..count) */
    double *crowd;         /* caller storage, capacity + 1 doubles */
    int32_t *order;        /* caller storage, capacity + 1 ints */
} imoabc_archive_t;

/* Number of elements each storage array of an archive of this capacity holds. */
#define IMOABC_ARCHIVE_SLOTS(capacity) ((capacity) + 1)

/* Lay an archive over caller storage: slots, crowd and order each hold
 * capacity + 1 elements (one spare for the candidate while pruning).
 * Errors: INVAL (NULL, capacity < 2), CAPACITY (capacity > IMOABC_MAX_ARCHIVE). */
imoabc_status_t imoabc_archive_init(imoabc_archive_t *ar, imoabc_path_t *slots,
                                    double *crowd, int32_t *order, int32_t capacity);

/* Remove all members. */
void imoabc_archive_clear(imoabc_archive_t *ar);

/* Offer an evaluated path. Writes 1 to *inserted when it joined the archive
 * (dominated members are removed), 0 when it was dominated or a duplicate,
 * or when it was the most crowded after a prune. Errors: INVAL. */
imoabc_status_t imoabc_archive_offer(imoabc_archive_t *ar, const imoabc_path_t *path,
                                     int32_t *inserted);

/* Indices of the members with the largest length and the largest safety. */
imoabc_status_t imoabc_archive_extremes(const imoabc_archive_t *ar, int32_t *longest,
                                        int32_t *least_safe);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_ARCHIVE_H */
