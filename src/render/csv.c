/*
 * render/csv.c - strict readers for the CSV files imoabc-plan and
 * imoabc-bench write. A reader either returns every row or an error that
 * names file:line; it never guesses.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "mapio/file.h"
#include "render/canvas.h"

#define LINE_MAX_CHARS 512
#define MAX_FIELDS 4
/* A bound on the lines read, so that a runaway file ends with an error. */
#define MAX_LINES 100000000L

typedef struct {
    FILE *fp;
    const char *path;
    long line;
    char buf[LINE_MAX_CHARS + 2];
    char *field[MAX_FIELDS];
    int32_t nfields;
    int32_t io_error; /* 1 when reading failed (not the contents) */
} csv_t;

/* Next line split on commas. Returns 1 with a line, 0 at end of file,
 * -1 on error (err filled). Blank lines are errors except at the very end. */
static int csv_next(csv_t *c, imoabc_error_t *err)
{
    size_t n;
    char *p;
    if (c->line >= MAX_LINES) {
        (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c->path, (int32_t)c->line, "too many lines");
        return -1;
    }
    if (fgets(c->buf, (int)sizeof c->buf, c->fp) == NULL) {
        if (ferror(c->fp)) {
            c->io_error = 1;
            (void)imoabc_error_fail(err, IMOABC_ERR_IO, c->path, (int32_t)(c->line + 1),
                                    "read error: %s", strerror(errno));
            return -1;
        }
        return 0;
    }
    c->line++;
    n = strlen(c->buf);
    if (n > 0 && c->buf[n - 1] == '\n') {
        c->buf[--n] = '\0';
    } else if (!feof(c->fp)) {
        (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c->path, (int32_t)c->line,
                                "line longer than %d characters", LINE_MAX_CHARS);
        return -1;
    }
    if (n > 0 && c->buf[n - 1] == '\r') {
        c->buf[--n] = '\0';
    }
    if (strlen(c->buf) != n) {
        (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c->path, (int32_t)c->line,
                                "NUL byte in line");
        return -1;
    }
    if (n == 0) {
        int ch = fgetc(c->fp);
        if (ch == EOF) {
            return 0;
        }
        (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c->path, (int32_t)c->line, "empty line");
        return -1;
    }
    c->nfields = 0;
    p = c->buf;
    while (c->nfields < MAX_FIELDS) {
        char *comma = strchr(p, ',');
        c->field[c->nfields++] = p;
        if (comma == NULL) {
            return 1;
        }
        *comma = '\0';
        p = comma + 1;
    }
    /* More commas than fields. */
    c->nfields = MAX_FIELDS + 1;
    return 1;
}

static int parse_long(const char *s, long *out)
{
    char *end;
    long v;
    if (*s == '\0' || *s == ' ' || *s == '\t' || *s == '+') {
        return 0;
    }
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno != 0 || *end != '\0') {
        return 0;
    }
    *out = v;
    return 1;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    double v;
    if (*s == '\0' || *s == ' ' || *s == '\t') {
        return 0;
    }
    errno = 0;
    v = strtod(s, &end);
    if (errno == ERANGE || *end != '\0' || !isfinite(v)) {
        return 0;
    }
    *out = v;
    return 1;
}

static imoabc_status_t csv_open(csv_t *c, const char *path, const char *header, imoabc_error_t *err)
{
    imoabc_error_t why;
    int r;
    memset(c, 0, sizeof *c);
    c->path = path;
    if (path == NULL || path[0] == '\0') {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no CSV file name");
    }
    c->fp = imoabc_file_open_regular(path, &why);
    if (c->fp == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "cannot open: %s", why.reason);
    }
    r = csv_next(c, err);
    if (r < 0) {
        fclose(c->fp);
        return c->io_error ? IMOABC_ERR_IO : IMOABC_ERR_PARSE;
    }
    if (r == 0) {
        fclose(c->fp);
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 1,
                                 "empty file, expected header \"%s\"", header);
    }
    {
        /* Re-join the split header to compare it whole. */
        char joined[LINE_MAX_CHARS + 2] = "";
        int32_t i;
        size_t used = 0;
        for (i = 0; i < c->nfields && i < MAX_FIELDS; i++) {
            int w =
                snprintf(joined + used, sizeof joined - used, "%s%s", i ? "," : "", c->field[i]);
            if (w < 0 || (size_t)w >= sizeof joined - used) {
                break;
            }
            used += (size_t)w;
        }
        if (c->nfields > MAX_FIELDS || strcmp(joined, header) != 0) {
            fclose(c->fp);
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 1, "header is not \"%s\"",
                                     header);
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t row_fields(const csv_t *c, int32_t want, imoabc_error_t *err)
{
    if (c->nfields != want) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, c->path, (int32_t)c->line,
                                 "expected %d fields", (int)want);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_render_read_front_csv(const char *csv_path, imoabc_objectives_t *objs,
                                             int32_t cap, int32_t *count, int32_t *knee,
                                             imoabc_error_t *err)
{
    csv_t c;
    imoabc_status_t st;
    int32_t n = 0, k = -1;
    int r;
    if (objs == NULL || count == NULL || knee == NULL || cap < 0) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "front CSV: NULL output or negative capacity");
    }
    st = csv_open(&c, csv_path, "path,length,safety,knee", err);
    if (st != IMOABC_OK) {
        return st;
    }
    while ((r = csv_next(&c, err)) == 1) {
        long id, kn;
        double len, saf;
        st = row_fields(&c, 4, err);
        if (st != IMOABC_OK) {
            break;
        }
        if (!parse_long(c.field[0], &id) || id != (long)n) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "path id \"%s\", expected %d", c.field[0], (int)n);
            break;
        }
        if (!parse_double(c.field[1], &len) || len < 0.0 || !parse_double(c.field[2], &saf) ||
            saf < 0.0) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "length and safety must be finite numbers >= 0");
            break;
        }
        if (!parse_long(c.field[3], &kn) || (kn != 0 && kn != 1)) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "knee must be 0 or 1");
            break;
        }
        if (kn == 1 && k >= 0) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "second knee row (first was path %d)", (int)k);
            break;
        }
        if (n >= cap) {
            st = imoabc_error_fail(err, IMOABC_ERR_CAPACITY, c.path, (int32_t)c.line,
                                   "more than %d solutions", (int)cap);
            break;
        }
        objs[n].length = len;
        objs[n].safety = saf;
        if (kn == 1) {
            k = n;
        }
        n++;
    }
    if (r < 0 && st == IMOABC_OK) {
        st = c.io_error ? IMOABC_ERR_IO : IMOABC_ERR_PARSE;
    }
    fclose(c.fp);
    if (st == IMOABC_OK) {
        *count = n;
        *knee = k;
    }
    return st;
}

imoabc_status_t imoabc_render_read_paths_csv(const char *csv_path, imoabc_path_t *paths,
                                             int32_t cap, int32_t *count, imoabc_error_t *err)
{
    csv_t c;
    imoabc_status_t st;
    int32_t n = 0; /* paths started */
    int r;
    if (paths == NULL || count == NULL || cap < 0) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "paths CSV: NULL output or negative capacity");
    }
    st = csv_open(&c, csv_path, "path,point,x,y", err);
    if (st != IMOABC_OK) {
        return st;
    }
    while ((r = csv_next(&c, err)) == 1) {
        long id, pt;
        double x, y;
        imoabc_path_t *p;
        st = row_fields(&c, 4, err);
        if (st != IMOABC_OK) {
            break;
        }
        if (!parse_long(c.field[0], &id) || !parse_long(c.field[1], &pt)) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "path and point must be integers");
            break;
        }
        if (!parse_double(c.field[2], &x) || !parse_double(c.field[3], &y)) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "x and y must be finite numbers");
            break;
        }
        if (id == (long)n && pt == 0) {
            /* A new path; the previous one must have a segment. */
            if (n > 0 && paths[n - 1].count < 2) {
                st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                       "path %d has only one point", (int)n - 1);
                break;
            }
            if (n >= cap) {
                st = imoabc_error_fail(err, IMOABC_ERR_CAPACITY, c.path, (int32_t)c.line,
                                       "more than %d paths", (int)cap);
                break;
            }
            memset(&paths[n], 0, sizeof paths[n]);
            n++;
        } else if (n == 0 || id != (long)(n - 1) || pt != (long)paths[n - 1].count) {
            if (n == 0) {
                /* Before any path the only row that fits starts path 0. */
                (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                        "path %ld point %ld out of order "
                                        "(expected path 0 point 0)", id, pt);
            } else {
                (void)imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                        "path %ld point %ld out of order (expected path %d "
                                        "point %d or path %d point 0)",
                                        id, pt, (int)n - 1, (int)paths[n - 1].count, (int)n);
            }
            st = IMOABC_ERR_PARSE;
            break;
        }
        p = &paths[n - 1];
        if (p->count >= IMOABC_MAX_PATH_POINTS) {
            st = imoabc_error_fail(err, IMOABC_ERR_CAPACITY, c.path, (int32_t)c.line,
                                   "path %d has more than %d points", (int)n - 1,
                                   IMOABC_MAX_PATH_POINTS);
            break;
        }
        p->pt[p->count].x = x;
        p->pt[p->count].y = y;
        p->count++;
    }
    if (r < 0 && st == IMOABC_OK) {
        st = c.io_error ? IMOABC_ERR_IO : IMOABC_ERR_PARSE;
    }
    if (st == IMOABC_OK && n > 0 && paths[n - 1].count < 2) {
        st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                               "path %d has only one point", (int)n - 1);
    }
    fclose(c.fp);
    if (st == IMOABC_OK) {
        *count = n;
    }
    return st;
}

imoabc_status_t imoabc_render_read_hv_csv(const char *csv_path, double *hv, int32_t cap,
                                          int32_t *runs, int32_t *iterations, imoabc_error_t *err)
{
    csv_t c;
    imoabc_status_t st;
    int32_t n = 0, run = -1, it_in_run = 0, per_run = -1;
    int r;
    if (hv == NULL || runs == NULL || iterations == NULL || cap < 0) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "Hv CSV: NULL output or negative capacity");
    }
    st = csv_open(&c, csv_path, "run,iteration,hv", err);
    if (st != IMOABC_OK) {
        return st;
    }
    while ((r = csv_next(&c, err)) == 1) {
        long rr, ii;
        double v;
        st = row_fields(&c, 3, err);
        if (st != IMOABC_OK) {
            break;
        }
        if (!parse_long(c.field[0], &rr) || !parse_long(c.field[1], &ii)) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "run and iteration must be integers");
            break;
        }
        if (!parse_double(c.field[2], &v) || v < 0.0 || v > 1.0) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "hv must be a number in [0, 1]");
            break;
        }
        if (rr == (long)run + 1 && ii == 0) {
            if (run >= 0 && per_run >= 0 && it_in_run != per_run) {
                st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                       "run %d has %d iterations, run 0 has %d", (int)run,
                                       (int)it_in_run, (int)per_run);
                break;
            }
            if (run == 0) {
                per_run = it_in_run;
            }
            run++;
            it_in_run = 0;
        } else if (rr != (long)run || ii != (long)it_in_run) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "run %ld iteration %ld out of order", rr, ii);
            break;
        }
        if (n >= cap) {
            st = imoabc_error_fail(err, IMOABC_ERR_CAPACITY, c.path, (int32_t)c.line,
                                   "more than %d values", (int)cap);
            break;
        }
        hv[n++] = v;
        it_in_run++;
    }
    if (r < 0 && st == IMOABC_OK) {
        st = c.io_error ? IMOABC_ERR_IO : IMOABC_ERR_PARSE;
    }
    if (st == IMOABC_OK) {
        if (run < 0) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, 0, "no rows");
        } else if (run == 0) {
            per_run = it_in_run;
        } else if (it_in_run != per_run) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, c.path, (int32_t)c.line,
                                   "run %d has %d iterations, run 0 has %d", (int)run,
                                   (int)it_in_run, (int)per_run);
        }
    }
    fclose(c.fp);
    if (st == IMOABC_OK) {
        *runs = run + 1;
        *iterations = per_run;
    }
    return st;
}
