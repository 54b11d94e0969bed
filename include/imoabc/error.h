/*
 * imoabc/error.h - the one shape of error detail: which file, which line,
 * and why, in plain words.
 *
 * Map I/O (imoabc/mapio.h: imoabc_map_error_t is this type, and the
 * regular-file open under every reader), rendering (imoabc/render.h) and
 * the LCM side (the payload and message checks, the log reader, the
 * daemon's options and create) all report detail in an imoabc_error_t
 * next to the status or result they return; the status says the kind of
 * error, the struct says where and why. Every function
 * that takes an imoabc_error_t * accepts NULL when the caller does not want
 * the detail, and leaves the struct alone when it succeeds unless its
 * header says otherwise.
 *
 * The struct is plain data (no pointers, fixed size, the caller's memory),
 * so the freestanding core may hold one. The functions below use stdio
 * (vsnprintf) and live outside the core, in libimoabc (src/util/error.c).
 */
#ifndef IMOABC_ERROR_H
#define IMOABC_ERROR_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    char file[256];   /* the file the error is about, "" when it is about no
                         file; a longer path keeps its end after "..." */
    int32_t line;     /* 1-based line in file, 0 when not applicable */
    char reason[200]; /* what is wrong, one line in plain words (cut to fit);
                         it does not repeat file or line */
} imoabc_error_t;

/* Enough bytes for any imoabc_error_format text, terminator included. */
#define IMOABC_ERROR_TEXT_MAX 480

/* Record an error and return status: err->file becomes file (NULL or ""
 * for none), err->line line, err->reason the printf-style message. err may
 * be NULL (nothing is written). Never fails. */
imoabc_status_t imoabc_error_fail(imoabc_error_t *err, imoabc_status_t status,
                                  const char *file, int32_t line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Set err to "no error" about file (NULL or "" for none): line 0, reason "".
 * err may be NULL. */
void imoabc_error_reset(imoabc_error_t *err, const char *file);

/* The one-line text users see: "file:line: reason", "file: reason" when
 * line is 0, or "reason" when file is "". Control bytes (an escape
 * sequence or carriage return quoted from a file) show as '?'; bytes of
 * 0x80 and up stay, they are UTF-8 text. out receives at most out_len
 * bytes, always terminated (IMOABC_ERROR_TEXT_MAX is always enough); err
 * NULL gives "". Returns out, for use in a printf argument list; when out
 * is NULL or out_len is 0 nothing is written and "" is returned. */
const char *imoabc_error_format(const imoabc_error_t *err, char *out, size_t out_len);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_ERROR_H */
