/*
 * movingai.c - MovingAI benchmark grids (.map) and scenarios (.scen).
 *
 * A .map is "type octile", "height H", "width W", "map", then H rows of W
 * characters; '.', 'G' and 'S' (swamp) are free, everything else ('@', 'O',
 * 'T', 'W', ...) is blocked. File row 0 is the top of the map; grid row 0 is
 * the bottom, so file row r becomes grid row H - 1 - r.
 */
#include <math.h>
#include <string.h>

#include "mapio/mapio_internal.h"

static int free_char(char ch)
{
    return ch == '.' || ch == 'G' || ch == 'S';
}

static imoabc_status_t mai_body(imoabc_mapio_reader_t *r, const char *path,
                                imoabc_map_info_t *out_info, imoabc_grid_t *grid,
                                imoabc_map_error_t *err)
{
    imoabc_mapio_tokens_t t;
    imoabc_status_t st = IMOABC_OK;
    int64_t width = -1, height = -1;
    int32_t width_line = 0, height_line = 0, row = 0, i;
    int rc;

    /* Header: type first, then height and width in either order, then map. */
    rc = imoabc_mapio_read_line(r, err);
    if (rc <= 0) {
        return rc < 0 ? (imoabc_status_t)rc
                      : imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1, "empty file");
    }
    imoabc_mapio_tokenize(r->buf, &t);
    if (t.count != 2 || strcmp(t.tok[0], "type") != 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                 "first line must be 'type octile'");
    }
    if (strcmp(t.tok[1], "octile") != 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                 "map type '%.40s' is not supported (only octile)", t.tok[1]);
    }
    for (i = 0; i < 8; i++) {
        int64_t v = 0;
        rc = imoabc_mapio_read_line(r, err);
        if (rc <= 0) {
            return rc < 0 ? (imoabc_status_t)rc
                          : imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                              "file ends inside the header (no 'map' line)");
        }
        imoabc_mapio_tokenize(r->buf, &t);
        if (t.count == 1 && strcmp(t.tok[0], "map") == 0) {
            break;
        }
        if (t.count == 2 && (strcmp(t.tok[0], "height") == 0 || strcmp(t.tok[0], "width") == 0)) {
            int is_h = t.tok[0][0] == 'h';
            if ((is_h ? height_line : width_line) != 0) {
                return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                         "duplicate '%s' line", t.tok[0]);
            }
            if (imoabc_mapio_parse_uint(t.tok[1], 1000000000L, &v) != 0 || v < 1) {
                if (t.tok[1][strspn(t.tok[1], "0123456789")] == '\0' && t.tok[1][0] != '\0' &&
                    strspn(t.tok[1], "0") < strlen(t.tok[1])) {
                    /* A positive integer, only too large for any grid. */
                    return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, path, r->line,
                                             "%s %.40s is beyond this build's %d a side",
                                             t.tok[0], t.tok[1], IMOABC_MAX_GRID_DIM);
                }
                return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                         "%s must be a positive integer, not '%.40s'", t.tok[0],
                                         t.tok[1]);
            }
            if (is_h) {
                height = v;
                height_line = r->line;
            } else {
                width = v;
                width_line = r->line;
            }
            continue;
        }
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                 "expected 'height H', 'width W' or 'map'");
    }
    if (i == 8) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line, "header too long");
    }
    if (height_line == 0 || width_line == 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                 "'map' before the %s line", height_line == 0 ? "height" : "width");
    }
    st = imoabc_mapio_check_dims(width, height, path,
                                 width > height ? width_line : height_line, err);
    if (st != IMOABC_OK) {
        return st;
    }
    if (grid != NULL) {
        st = imoabc_mapio_check_grid(grid, (int32_t)width, (int32_t)height, path, err);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    if (out_info != NULL) {
        out_info->width = (int32_t)width;
        out_info->height = (int32_t)height;
        out_info->resolution = 1.0;
        out_info->origin_x = 0.0;
        out_info->origin_y = 0.0;
    }

    for (row = 0; row < height; row++) {
        int32_t cy = (int32_t)height - 1 - row;
        int32_t col;
        rc = imoabc_mapio_read_line(r, err);
        if (rc < 0) {
            return (imoabc_status_t)rc;
        }
        if (rc == 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                     "map ends after %d of %lld rows", (int)row,
                                     (long long)height);
        }
        if (r->len != width) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                     "row %d has %d characters, expected width %lld", (int)row,
                                     (int)r->len, (long long)width);
        }
        if (grid == NULL) {
            continue;
        }
        for (col = 0; col < r->len; col++) {
            if (!free_char(r->buf[col])) {
                st = imoabc_grid_set_cell(grid, col, cy, 1.0f, 1);
                if (st != IMOABC_OK) {
                    (void)imoabc_error_fail(err, st, path, r->line,
                                            "the grid rejected cell (%d, %d)", (int)col,
                                            (int)cy);
                    return st;
                }
            }
        }
    }
    /* Only blank lines may follow the last row. */
    for (i = 0; i <= IMOABC_MAPIO_MAX_LINES; i++) { /* the reader stops at the cap */
        rc = imoabc_mapio_read_line(r, err);
        if (rc < 0) {
            return (imoabc_status_t)rc;
        }
        if (rc == 0) {
            break;
        }
        imoabc_mapio_tokenize(r->buf, &t);
        if (t.count != 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                     "text after the last of %lld rows", (long long)height);
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t mai_read(const char *path, imoabc_map_info_t *out_info,
                                imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    imoabc_mapio_reader_t r;
    imoabc_status_t st = imoabc_mapio_open(&r, path, err);

    if (st != IMOABC_OK) {
        return st;
    }
    st = mai_body(&r, path, out_info, grid, err);
    imoabc_mapio_close(&r);
    return st;
}

imoabc_status_t imoabc_mapio_movingai_probe(const char *path, imoabc_map_info_t *info,
                                            imoabc_map_error_t *err)
{
    return mai_read(path, info, NULL, err);
}

imoabc_status_t imoabc_mapio_movingai_load(const char *path, const imoabc_map_info_t *info,
                                           imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    (void)info;
    return mai_read(path, NULL, grid, err);
}

/* ---- .scen -------------------------------------------------------------- */

/* Split a scenario line into exactly 9 fields: by tabs when it has any (a
 * map name may then hold spaces), else by blanks. Blanks and tabs at the
 * line's end are no field (editors and generators leave them). Returns the
 * field count. */
static int32_t scen_fields(char *s, char **f)
{
    int32_t n = 0, i = 0;
    size_t len = strlen(s);
    int tabs;

    while (len > 0 && (s[len - 1] == ' ' || s[len - 1] == '\t')) {
        s[--len] = '\0';
    }
    tabs = strchr(s, '\t') != NULL;

    if (tabs) {
        f[n++] = s;
        for (i = 0; i <= IMOABC_MAPIO_LINE_MAX && s[i] != '\0'; i++) {
            if (s[i] == '\t') {
                s[i] = '\0';
                if (n < 10) {
                    f[n] = &s[i + 1];
                }
                n++;
            }
        }
        return n;
    }
    {
        imoabc_mapio_tokens_t t;
        imoabc_mapio_tokenize(s, &t);
        for (i = 0; i < t.stored && i < 10; i++) {
            f[i] = t.tok[i];
        }
        return t.count;
    }
}

/* Parse one scenario line (fields already split) into start and goal. */
static imoabc_status_t scen_entry(char *const *f, int32_t line, const char *path,
                                  int32_t map_width, int32_t map_height, double resolution,
                                  imoabc_point_t *start, imoabc_point_t *goal,
                                  imoabc_map_error_t *err)
{
    int64_t v[7];
    double opt = 0.0;
    char why[96];
    int32_t k;

    /* Fields 0 and 2..7 are integers; field 1 is the map name. */
    for (k = 0; k < 7; k++) {
        const char *s = f[k == 0 ? 0 : k + 1];
        if (imoabc_mapio_parse_uint(s, 1000000000L, &v[k]) != 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, line,
                                     "field %d ('%.40s') must be a non-negative integer",
                                     (int)(k == 0 ? 1 : k + 2), s);
        }
    }
    if (imoabc_mapio_parse_double(f[8], &opt, why, sizeof why) != 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, line, "optimal length: %s", why);
    }
    /* v: bucket, width, height, startx, starty, goalx, goaly */
    if (v[3] >= v[1] || v[5] >= v[1] || v[4] >= v[2] || v[6] >= v[2]) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, line,
                                 "start or goal lies outside the scenario's %lld x %lld map",
                                 (long long)v[1], (long long)v[2]);
    }
    if (v[1] != map_width || v[2] != map_height) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, line,
                                 "scenario is for a map of %lld x %lld cells, not %d x %d",
                                 (long long)v[1], (long long)v[2], (int)map_width,
                                 (int)map_height);
    }
    /* Cell centres; file y counts rows from the top. */
    start->x = ((double)v[3] + 0.5) * resolution;
    start->y = ((double)(map_height - 1 - v[4]) + 0.5) * resolution;
    goal->x = ((double)v[5] + 0.5) * resolution;
    goal->y = ((double)(map_height - 1 - v[6]) + 0.5) * resolution;
    return IMOABC_OK;
}

static imoabc_status_t scen_body(imoabc_mapio_reader_t *r, const char *path, int32_t index,
                                 int32_t map_width, int32_t map_height, double resolution,
                                 imoabc_point_t *start, imoabc_point_t *goal,
                                 imoabc_map_error_t *err)
{
    imoabc_mapio_tokens_t t;
    int32_t i, seen = -1;
    int rc;

    rc = imoabc_mapio_read_line(r, err);
    if (rc < 0) {
        return (imoabc_status_t)rc;
    }
    imoabc_mapio_tokenize(r->buf, &t);
    if (rc == 0 || t.count != 2 || strcmp(t.tok[0], "version") != 0 ||
        (strcmp(t.tok[1], "1") != 0 && strcmp(t.tok[1], "1.0") != 0)) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 1,
                                 "first line must be 'version 1'");
    }
    for (i = 0; i <= IMOABC_MAPIO_MAX_LINES; i++) { /* the reader stops at the cap */
        char *f[10];
        int32_t n, k, blank = 1;

        rc = imoabc_mapio_read_line(r, err);
        if (rc < 0) {
            return (imoabc_status_t)rc;
        }
        if (rc == 0) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                     "no scenario %d: the file has %d (counted from 0)",
                                     (int)index, (int)(seen + 1));
        }
        for (k = 0; k < r->len; k++) {
            if (r->buf[k] != ' ' && r->buf[k] != '\t') {
                blank = 0;
                break;
            }
        }
        if (blank) {
            continue;
        }
        seen++;
        if (seen != index) {
            continue;
        }
        n = scen_fields(r->buf, f);
        if (n != 9) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, r->line,
                                     "scenario line has %d fields, expected 9 (bucket map "
                                     "width height startx starty goalx goaly optimal)",
                                     (int)n);
        }
        return scen_entry(f, r->line, path, map_width, map_height, resolution, start, goal,
                          err);
    }
    return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, path, 0, "too many lines");
}

imoabc_status_t imoabc_scen_read(const char *path, int32_t index, int32_t map_width,
                                 int32_t map_height, double resolution, imoabc_point_t *start,
                                 imoabc_point_t *goal, imoabc_map_error_t *err)
{
    imoabc_mapio_reader_t r;
    imoabc_status_t st;

    if (path == NULL || start == NULL || goal == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, IMOABC_MAPIO_SHOWN(path), 0,
                                 "scen_read needs a path, start and goal");
    }
    imoabc_error_reset(err, path);
    if (index < 0 || map_width < 1 || map_height < 1 || !(resolution > 0.0) ||
        !isfinite(resolution)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "index must be >= 0, the map's size >= 1 x 1 and resolution a "
                                 "positive number");
    }
    st = imoabc_mapio_open(&r, path, err);
    if (st != IMOABC_OK) {
        return st;
    }
    st = scen_body(&r, path, index, map_width, map_height, resolution, start, goal, err);
    imoabc_mapio_close(&r);
    return st;
}
