/*
 * imoabc/status.h - the one status enum of libimoabc.
 *
 * Every public function that can fail returns an imoabc_status_t: 0 on
 * success, a negative code otherwise. Results travel through out-parameters.
 */
#ifndef IMOABC_STATUS_H
#define IMOABC_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    IMOABC_OK = 0,
    IMOABC_ERR_INVAL = -1,       /* a NULL pointer, NaN or out-of-range argument */
    IMOABC_ERR_NOMEM = -2,       /* the caller's buffer is smaller than required */
    IMOABC_ERR_CAPACITY = -3,    /* a compile-time capacity would be exceeded */
    IMOABC_ERR_OUTSIDE = -4,     /* a point lies outside the map */
    IMOABC_ERR_BLOCKED = -5,     /* a point lies in a blocked cell */
    IMOABC_ERR_COLLISION = -6,   /* a path or segment crosses a blocked cell */
    IMOABC_ERR_NO_PATH = -7,     /* no collision-free path was found */
    IMOABC_ERR_STATE = -8,       /* call out of order (e.g. step before init) */
    IMOABC_ERR_IO = -9,          /* a file could not be opened or read */
    IMOABC_ERR_PARSE = -10,      /* a file's contents are malformed */
    IMOABC_ERR_FORMAT = -11,     /* unknown or unsupported file format */
    IMOABC_ERR_DONE = -12        /* the algorithm has run its last iteration */
} imoabc_status_t;

/* A short, static, human-readable description of a status. Never NULL. */
const char *imoabc_status_str(imoabc_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_STATUS_H */
