/*
 * util.c - the pieces every map reader shares: a bounded line reader,
 * tokens and strict number parsing (errors are filled by imoabc_error_fail,
 * imoabc/error.h).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mapio/mapio_internal.h"

imoabc_status_t imoabc_mapio_open(imoabc_mapio_reader_t *r, const char *path,
                                  imoabc_map_error_t *err)
{
    imoabc_error_t why;

    r->path = path;
    r->line = 0;
    r->len = 0;
    r->buf[0] = '\0';
    r->fp = imoabc_file_open_regular(path, &why);
    if (r->fp == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "cannot open: %s", why.reason);
    }
    return IMOABC_OK;
}

void imoabc_mapio_close(imoabc_mapio_reader_t *r)
{
    if (r->fp != NULL) {
        (void)fclose(r->fp);
        r->fp = NULL;
    }
}

int imoabc_mapio_read_line(imoabc_mapio_reader_t *r, imoabc_map_error_t *err)
{
    int32_t n = 0;
    int32_t i;
    int got = 0;

    /* One character per pass; a line may hold LINE_MAX characters plus a CR,
     * and one more character is enough to know it is too long. */
    for (i = 0; i < IMOABC_MAPIO_LINE_MAX + 3; i++) {
        int c = getc(r->fp);
        if (c == EOF) {
            break;
        }
        got = 1;
        if (c == '\n') {
            break;
        }
        if (c == '\0') {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, r->path, r->line + 1,
                                     "NUL byte in a text line (binary file?)");
        }
        if (n >= IMOABC_MAPIO_LINE_MAX + 1) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, r->path, r->line + 1,
                                     "line longer than %d characters",
                                     IMOABC_MAPIO_LINE_MAX);
        }
        r->buf[n++] = (char)c;
    }
    if (ferror(r->fp)) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, r->path, r->line + 1, "read error");
    }
    if (!got) {
        r->len = 0;
        r->buf[0] = '\0';
        return 0;
    }
    if (n > 0 && r->buf[n - 1] == '\r') {
        n--;
    }
    if (n > IMOABC_MAPIO_LINE_MAX) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, r->path, r->line + 1,
                                 "line longer than %d characters", IMOABC_MAPIO_LINE_MAX);
    }
    if (r->line >= IMOABC_MAPIO_MAX_LINES) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, r->path, r->line,
                                 "file has more than %ld lines", (long)IMOABC_MAPIO_MAX_LINES);
    }
    r->buf[n] = '\0';
    if (r->line == 0 && n >= 3 && (unsigned char)r->buf[0] == 0xEFu &&
        (unsigned char)r->buf[1] == 0xBBu && (unsigned char)r->buf[2] == 0xBFu) {
        /* A UTF-8 byte-order mark, as some editors write one: not text. */
        memmove(r->buf, r->buf + 3, (size_t)(n - 3) + 1u);
        n -= 3;
    }
    r->len = n;
    r->line++;
    return 1;
}

void imoabc_mapio_tokenize(char *s, imoabc_mapio_tokens_t *t)
{
    int32_t i = 0;

    t->count = 0;
    t->stored = 0;
    /* s is one line from the reader, so at most LINE_MAX characters. */
    while (i <= IMOABC_MAPIO_LINE_MAX && s[i] != '\0') {
        if (s[i] == ' ' || s[i] == '\t') {
            s[i] = '\0';
            i++;
            continue;
        }
        if (s[i] == '#') {
            s[i] = '\0';
            break;
        }
        if (t->stored < IMOABC_MAPIO_MAX_TOKENS) {
            t->tok[t->stored++] = &s[i];
        }
        t->count++;
        while (i <= IMOABC_MAPIO_LINE_MAX && s[i] != '\0' && s[i] != ' ' && s[i] != '\t' &&
               s[i] != '#') {
            i++;
        }
        if (s[i] == '#') {
            s[i] = '\0';
            break;
        }
    }
}

/* a equals the lower-case word b, ignoring a's case. */
static int lower_equals(const char *a, const char *b)
{
    size_t i, n = strlen(b);
    for (i = 0; i <= n; i++) {
        if (tolower((unsigned char)a[i]) != b[i]) {
            return 0;
        }
        if (b[i] == '\0') {
            return 1;
        }
    }
    return 0;
}

int imoabc_mapio_parse_double(const char *s, double *out, char *why, size_t why_len)
{
    const char *body = s;
    char *end = NULL;
    double v;
    size_t i;
    size_t n = strlen(s);

    if (n == 0) {
        (void)snprintf(why, why_len, "empty number");
        return -1;
    }
    if (*body == '+' || *body == '-') {
        body++;
    }
    if (lower_equals(body, "nan") || lower_equals(body, "inf") ||
        lower_equals(body, "infinity") || lower_equals(body, ".nan") ||
        lower_equals(body, ".inf")) {
        (void)snprintf(why, why_len, "'%.40s' is not a finite number", s);
        return -1;
    }
    /* Plain decimal only: no hex floats, no locale surprises beyond '.'. */
    for (i = 0; i < n; i++) {
        char c = s[i];
        if (!(isdigit((unsigned char)c) || c == '+' || c == '-' || c == '.' || c == 'e' ||
              c == 'E')) {
            (void)snprintf(why, why_len, "'%.40s' is not a number", s);
            return -1;
        }
    }
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0') {
        (void)snprintf(why, why_len, "'%.40s' is not a number", s);
        return -1;
    }
    if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0)) {
        (void)snprintf(why, why_len, "'%.40s' is out of range (not finite)", s);
        return -1;
    }
    *out = v;
    return 0;
}

int imoabc_mapio_parse_uint(const char *s, int64_t max, int64_t *out)
{
    int64_t v = 0;
    int32_t i;

    if (s[0] == '\0') {
        return -1;
    }
    for (i = 0; s[i] != '\0'; i++) {
        if (i >= 18 || !isdigit((unsigned char)s[i])) {
            return -1;
        }
        v = v * 10 + (s[i] - '0');
    }
    if (v > max) {
        return -1;
    }
    *out = v;
    return 0;
}

int imoabc_mapio_has_suffix(const char *path, const char *suffix)
{
    size_t n = strlen(path);
    size_t m = strlen(suffix);
    size_t i;

    if (m > n) {
        return 0;
    }
    for (i = 0; i < m; i++) {
        if (tolower((unsigned char)path[n - m + i]) != tolower((unsigned char)suffix[i])) {
            return 0;
        }
    }
    return 1;
}

void imoabc_mapio_stem(const char *path, char *out, size_t out_len)
{
    const char *base = strrchr(path, '/');
    const char *dot;
    size_t n;

    base = (base == NULL) ? path : base + 1;
    dot = strrchr(base, '.');
    n = (dot == NULL || dot == base) ? strlen(base) : (size_t)(dot - base);
    if (n > out_len - 1) {
        n = out_len - 1;
    }
    memcpy(out, base, n);
    out[n] = '\0';
}

imoabc_status_t imoabc_mapio_check_dims(int64_t width, int64_t height, const char *path,
                                        int32_t line, imoabc_map_error_t *err)
{
    if (width < 1 || height < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, line,
                                 "map has no cells (%lld x %lld)", (long long)width,
                                 (long long)height);
    }
    if (width > IMOABC_MAX_GRID_DIM || height > IMOABC_MAX_GRID_DIM ||
        width * height > (int64_t)IMOABC_MAX_CELLS) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, path, line,
                                 "map is %lld x %lld cells; this build allows %d a side "
                                 "and %ld in all",
                                 (long long)width, (long long)height, IMOABC_MAX_GRID_DIM,
                                 (long)IMOABC_MAX_CELLS);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_mapio_check_grid(const imoabc_grid_t *grid, int32_t width,
                                        int32_t height, const char *path,
                                        imoabc_map_error_t *err)
{
    if (grid->width != width || grid->height != height) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "grid is %d x %d cells but the map is %d x %d; "
                                 "initialise it with the probed dimensions",
                                 (int)grid->width, (int)grid->height, (int)width, (int)height);
    }
    return IMOABC_OK;
}
