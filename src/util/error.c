/*
 * util/error.c - filling and printing imoabc_error_t (imoabc/error.h), the
 * error detail of map I/O, rendering and the LCM checks. Outside the core:
 * it uses stdio.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "imoabc/error.h"

/* Keep the end of a long path: the file name is what a reader needs. */
static void copy_file(char *dst, size_t dst_len, const char *file)
{
    size_t n;

    if (file == NULL) {
        file = "";
    }
    n = strlen(file);
    if (n < dst_len) {
        memcpy(dst, file, n + 1);
        return;
    }
    /* "..." plus the last dst_len - 4 characters and the NUL. */
    memcpy(dst, "...", 3);
    memcpy(dst + 3, file + (n - (dst_len - 4)), dst_len - 4);
    dst[dst_len - 1] = '\0';
}

void imoabc_error_reset(imoabc_error_t *err, const char *file)
{
    if (err == NULL) {
        return;
    }
    copy_file(err->file, sizeof err->file, file);
    err->line = 0;
    err->reason[0] = '\0';
}

imoabc_status_t imoabc_error_fail(imoabc_error_t *err, imoabc_status_t status,
                                  const char *file, int32_t line, const char *fmt, ...)
{
    va_list ap;

    if (err == NULL) {
        return status;
    }
    copy_file(err->file, sizeof err->file, file);
    err->line = line;
    va_start(ap, fmt);
    (void)vsnprintf(err->reason, sizeof err->reason, fmt, ap);
    va_end(ap);
    return status;
}

const char *imoabc_error_format(const imoabc_error_t *err, char *out, size_t out_len)
{
    size_t i;

    if (out == NULL || out_len == 0) {
        return "";
    }
    if (err == NULL) {
        out[0] = '\0';
        return out;
    }
    if (err->file[0] == '\0') {
        (void)snprintf(out, out_len, "%s", err->reason);
    } else if (err->line > 0) {
        (void)snprintf(out, out_len, "%s:%d: %s", err->file, (int)err->line, err->reason);
    } else {
        (void)snprintf(out, out_len, "%s: %s", err->file, err->reason);
    }
    /* A reason may quote the file: control bytes (an escape sequence, a
     * carriage return) would act on the user's terminal, so they show as
     * '?'. Bytes of 0x80 and up stay: they are UTF-8 text. */
    for (i = 0; i < out_len && out[i] != '\0'; ++i) {
        unsigned char c = (unsigned char)out[i];
        if (c < 0x20u || c == 0x7Fu) {
            out[i] = '?';
        }
    }
    return out;
}
