/*
 * native.c - the native text map (docs/map-format.md).
 *
 * Two passes over the file, because lines come in any order: pass 1 reads
 * the header lines (size, resolution, ...) and checks the syntax and shape
 * of every obstacle; pass 2, with the map rectangle known, checks that each
 * obstacle overlaps the map and, when loading, rasterizes it.
 */
#include <math.h>
#include <string.h>

#include "imoabc/metrics.h"
#include "mapio/mapio_internal.h"

/* How far W / R may be from an integer and still count as one. */
#define NATIVE_CELL_TOL 1e-9


enum {
    K_NAME,
    K_SIZE,
    K_RESOLUTION,
    K_ORIGIN,
    K_START,
    K_GOAL,
    K_NADIR,
    K_INFLATION, /* "inflation" and "inflation-radius" share one slot */
    K_COUNT
};

static const char *const k_names[K_COUNT] = {"name",  "size", "resolution", "origin",
                                             "start", "goal", "nadir",      "inflation"};

typedef struct {
    int32_t seen[K_COUNT];    /* line of each header keyword, 0 = absent */
    double size_w, size_h;    /* map units */
    double res;               /* map units per cell */
    double ox, oy;            /* map units */
    imoabc_point_t start, goal;
    imoabc_objectives_t nadir;
    int32_t inf_radius_form;  /* 1: inflation-radius, resolved after pass 1 */
    double inf_radius, inf_decay, inf_peak;
    imoabc_inflation_t inf;
    char name[64];
    int32_t width, height;    /* cells, after finish_header */
} native_hdr_t;

typedef struct {
    const char *path;
    int32_t line;
    imoabc_map_error_t *err;
} native_ctx_t;

static imoabc_status_t bad(const native_ctx_t *c, const char *what)
{
    return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line, "%s", what);
}

/* Parse tokens tok[0..n) as numbers into out, prefixing errors with kw. */
static imoabc_status_t numbers(const native_ctx_t *c, const char *kw, char *const *tok,
                               int32_t n, double *out)
{
    char why[96];
    int32_t i;

    for (i = 0; i < n; i++) {
        if (imoabc_mapio_parse_double(tok[i], &out[i], why, sizeof why) != 0) {
            return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line, "%s: %s",
                                     kw, why);
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t arg_count(const native_ctx_t *c, const char *kw, int32_t got,
                                 const char *want)
{
    return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                             "'%s' takes %s, got %d argument%s", kw, want, (int)got,
                             got == 1 ? "" : "s");
}

static imoabc_status_t header_line(const native_ctx_t *c, native_hdr_t *h, int32_t k,
                                   const imoabc_mapio_tokens_t *t)
{
    const char *kw = t->tok[0];
    int32_t nargs = t->count - 1;
    double v[3] = {0.0, 0.0, 0.0};
    imoabc_status_t st;
    int32_t i;

    if (h->seen[k] != 0) {
        return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                 "duplicate '%s' line (first given on line %d)", k_names[k],
                                 (int)h->seen[k]);
    }
    h->seen[k] = c->line;

    switch (k) {
    case K_NAME: {
        size_t used = 0;
        if (nargs < 1) {
            return arg_count(c, kw, nargs, "a name");
        }
        for (i = 1; i < t->stored; i++) {
            size_t n = strlen(t->tok[i]);
            if (used + n + (i > 1 ? 1u : 0u) > sizeof h->name - 1 || t->count > t->stored) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "name longer than %d characters",
                                         (int)(sizeof h->name - 1));
            }
            if (i > 1) {
                h->name[used++] = ' ';
            }
            memcpy(h->name + used, t->tok[i], n);
            used += n;
        }
        h->name[used] = '\0';
        return IMOABC_OK;
    }
    case K_SIZE:
        if (nargs != 2) {
            return arg_count(c, kw, nargs, "2 numbers (width height, map units)");
        }
        st = numbers(c, kw, &t->tok[1], 2, v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (!(v[0] > 0.0) || !(v[1] > 0.0)) {
            return bad(c, "size: width and height must be positive");
        }
        h->size_w = v[0];
        h->size_h = v[1];
        return IMOABC_OK;
    case K_RESOLUTION:
        if (nargs != 1) {
            return arg_count(c, kw, nargs, "1 number (map units per cell)");
        }
        st = numbers(c, kw, &t->tok[1], 1, v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (!(v[0] > 0.0)) {
            return bad(c, "resolution must be positive");
        }
        h->res = v[0];
        return IMOABC_OK;
    case K_ORIGIN:
    case K_START:
    case K_GOAL:
    case K_NADIR:
        if (nargs != 2) {
            return arg_count(c, kw, nargs,
                             k == K_NADIR ? "2 numbers (length safety)" : "2 numbers (x y)");
        }
        st = numbers(c, kw, &t->tok[1], 2, v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (k == K_ORIGIN) {
            h->ox = v[0];
            h->oy = v[1];
        } else if (k == K_START) {
            h->start.x = v[0];
            h->start.y = v[1];
        } else if (k == K_GOAL) {
            h->goal.x = v[0];
            h->goal.y = v[1];
        } else {
            h->nadir.length = v[0];
            h->nadir.safety = v[1];
            if (!imoabc_nadir_usable(h->nadir, 0.0)) {
                return bad(c, "nadir: length must be positive and safety at least 2^-20");
            }
        }
        return IMOABC_OK;
    case K_INFLATION:
        if (strcmp(kw, "inflation-radius") == 0) {
            if (nargs != 3) {
                return arg_count(c, kw, nargs, "3 numbers (radius decay peak)");
            }
            st = numbers(c, kw, &t->tok[1], 3, v);
            if (st != IMOABC_OK) {
                return st;
            }
            if (v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0 || v[2] > 1.0) {
                return bad(c, "inflation-radius: radius and decay must be >= 0, peak in [0, 1]");
            }
            h->inf_radius_form = 1;
            h->inf_radius = v[0];
            h->inf_decay = v[1];
            h->inf_peak = v[2];
            return IMOABC_OK;
        }
        if (nargs < 1) {
            return arg_count(c, kw, nargs, "layer values or 'none'");
        }
        if (nargs == 1 && strcmp(t->tok[1], "none") == 0) {
            h->inf.count = 0;
            return IMOABC_OK;
        }
        if (nargs > IMOABC_MAX_INFLATION_LAYERS) {
            return imoabc_error_fail(c->err, IMOABC_ERR_CAPACITY, c->path, c->line,
                                     "inflation: %d layers, this build allows at most %d",
                                     (int)nargs, IMOABC_MAX_INFLATION_LAYERS);
        }
        for (i = 0; i < nargs; i++) {
            char why[96];
            double x;
            if (imoabc_mapio_parse_double(t->tok[1 + i], &x, why, sizeof why) != 0) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "inflation: %s", why);
            }
            if (x < 0.0 || x > 1.0) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "inflation: layer %d value %g is outside [0, 1]",
                                         (int)(i + 1), x);
            }
            h->inf.layer_cost[i] = (float)x;
        }
        h->inf.count = nargs;
        return IMOABC_OK;
    default:
        break;
    }
    return bad(c, "internal: unhandled keyword");
}

static imoabc_status_t obstacle_line(const native_ctx_t *c, const native_hdr_t *h, int32_t pass,
                                     const imoabc_mapio_tokens_t *t, imoabc_grid_t *grid)
{
    const char *kw = t->tok[0];
    int32_t nargs = t->count - 1;
    double mx0 = h->ox, my0 = h->oy, mx1 = h->ox + h->size_w, my1 = h->oy + h->size_h;
    imoabc_status_t st;

    if (strcmp(kw, "rect") == 0) {
        double v[4];
        if (nargs != 4) {
            return arg_count(c, kw, nargs, "4 numbers (x0 y0 x1 y1)");
        }
        st = numbers(c, kw, &t->tok[1], 4, v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (v[0] == v[2] || v[1] == v[3]) {
            return bad(c, "rect has zero area");
        }
        if (pass == 2) {
            double ix = fmin(fmax(v[0], v[2]), mx1) - fmax(fmin(v[0], v[2]), mx0);
            double iy = fmin(fmax(v[1], v[3]), my1) - fmax(fmin(v[1], v[3]), my0);
            if (!(ix > 0.0) || !(iy > 0.0)) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "rect lies entirely outside the map "
                                         "[%g, %g] x [%g, %g]",
                                         mx0, mx1, my0, my1);
            }
            if (grid != NULL) {
                st = imoabc_grid_add_rect(grid, v[0], v[1], v[2], v[3]);
                if (st != IMOABC_OK) {
                    return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                             "the grid rejected the rect (%s)",
                                             imoabc_status_str(st));
                }
            }
        }
        return IMOABC_OK;
    }

    /* poly */
    {
        imoabc_point_t v[IMOABC_MAX_POLY_VERTICES];
        imoabc_point_t kept[IMOABC_MAX_POLY_VERTICES];
        double xy[2];
        const char *why;
        int32_t n = nargs / 2, i, at = 0, n_kept = 0;

        if (nargs % 2 != 0) {
            return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                     "'poly' takes x y pairs, got an odd count (%d) of numbers",
                                     (int)nargs);
        }
        if (n < 3) {
            return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                     "'poly' needs at least 3 vertices, got %d", (int)n);
        }
        if (n > IMOABC_MAX_POLY_VERTICES) {
            return imoabc_error_fail(c->err, IMOABC_ERR_CAPACITY, c->path, c->line,
                                     "poly has %d vertices, this build allows at most %d",
                                     (int)n, IMOABC_MAX_POLY_VERTICES);
        }
        for (i = 0; i < n; i++) {
            st = numbers(c, kw, &t->tok[1 + 2 * i], 2, xy);
            if (st != IMOABC_OK) {
                return st;
            }
            v[i].x = xy[0];
            v[i].y = xy[1];
        }
        why = imoabc_mapio_polygon_problem(v, n, &at, kept, &n_kept);
        if (why != NULL) {
            if (at > 0) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "%s (at vertex %d)", why, (int)at);
            }
            return bad(c, why);
        }
        if (pass == 2) {
            if (!(imoabc_mapio_clipped_area(v, n, mx0, my0, mx1, my1) > 0.0)) {
                return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                         "poly lies entirely outside the map "
                                         "[%g, %g] x [%g, %g]",
                                         mx0, mx1, my0, my1);
            }
            if (grid != NULL) {
                st = imoabc_grid_add_polygon(grid, kept, n_kept);
                if (st != IMOABC_OK) {
                    return imoabc_error_fail(
                        c->err, st == IMOABC_ERR_CAPACITY ? st : IMOABC_ERR_PARSE, c->path,
                        c->line, "the grid rejected the polygon (%s)", imoabc_status_str(st));
                }
            }
        }
        return IMOABC_OK;
    }
}

static int32_t header_keyword(const char *kw)
{
    int32_t k;
    if (strcmp(kw, "inflation-radius") == 0) {
        return K_INFLATION;
    }
    for (k = 0; k < K_COUNT; k++) {
        if (strcmp(kw, k_names[k]) == 0) {
            return k;
        }
    }
    return -1;
}

static imoabc_status_t run_pass(const char *path, native_hdr_t *h, int32_t pass,
                                imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    imoabc_mapio_reader_t r;
    imoabc_mapio_tokens_t t;
    native_ctx_t c;
    imoabc_status_t st;
    int32_t i;
    int rc;

    st = imoabc_mapio_open(&r, path, err);
    if (st != IMOABC_OK) {
        return st;
    }
    c.path = path;
    c.err = err;
    c.line = 1;
    rc = imoabc_mapio_read_line(&r, err);
    if (rc <= 0) {
        imoabc_mapio_close(&r);
        return rc < 0 ? (imoabc_status_t)rc
                      : imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1, "empty file");
    }
    imoabc_mapio_tokenize(r.buf, &t);
    if (t.count != 2 || strcmp(t.tok[0], "imoabc-map") != 0 || strcmp(t.tok[1], "1") != 0) {
        imoabc_mapio_close(&r);
        return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                                 "first line must be 'imoabc-map 1'");
    }
    st = IMOABC_OK;
    for (i = 0; i <= IMOABC_MAPIO_MAX_LINES; i++) { /* the reader stops at the cap */
        int32_t k;
        rc = imoabc_mapio_read_line(&r, err);
        if (rc <= 0) {
            st = (imoabc_status_t)rc;
            break;
        }
        c.line = r.line;
        imoabc_mapio_tokenize(r.buf, &t);
        if (t.count == 0) {
            continue;
        }
        if (strcmp(t.tok[0], "rect") == 0 || strcmp(t.tok[0], "poly") == 0) {
            st = obstacle_line(&c, h, pass, &t, grid);
        } else if ((k = header_keyword(t.tok[0])) >= 0) {
            st = pass == 1 ? header_line(&c, h, k, &t) : IMOABC_OK;
        } else {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, path, c.line,
                                   "unknown keyword '%.40s'", t.tok[0]);
        }
        if (st != IMOABC_OK) {
            break;
        }
    }
    imoabc_mapio_close(&r);
    return st;
}

static int point_in_map(const native_hdr_t *h, imoabc_point_t p)
{
    return p.x >= h->ox && p.x <= h->ox + h->size_w && p.y >= h->oy &&
           p.y <= h->oy + h->size_h;
}

/* After pass 1: required lines present, cell counts, points inside. */
static imoabc_status_t finish_header(const char *path, native_hdr_t *h,
                                     imoabc_map_error_t *err)
{
    double qw, qh, nw, nh;
    imoabc_status_t st;

    if (h->seen[K_SIZE] == 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 0,
                                 "missing 'size W H' line (map units)");
    }
    if (h->seen[K_RESOLUTION] == 0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 0,
                                 "missing 'resolution R' line (map units per cell)");
    }
    qw = h->size_w / h->res;
    qh = h->size_h / h->res;
    /* Compare in double before any conversion: huge sizes must not wrap. */
    if (qw > (double)IMOABC_MAX_GRID_DIM + 0.5 || qh > (double)IMOABC_MAX_GRID_DIM + 0.5 ||
        qw * qh > (double)IMOABC_MAX_CELLS + 0.5) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, path, h->seen[K_SIZE],
                                 "map is %.6g x %.6g cells; this build allows %d a side and "
                                 "%ld in all",
                                 qw, qh, IMOABC_MAX_GRID_DIM, (long)IMOABC_MAX_CELLS);
    }
    nw = floor(qw + 0.5);
    nh = floor(qh + 0.5);
    if (fabs(qw - nw) > NATIVE_CELL_TOL * fmax(1.0, nw) ||
        fabs(qh - nh) > NATIVE_CELL_TOL * fmax(1.0, nh)) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_SIZE],
                                 "size %g x %g is not a whole number of %g-unit cells "
                                 "(%.6g x %.6g)",
                                 h->size_w, h->size_h, h->res, qw, qh);
    }
    if (nw < 1.0 || nh < 1.0) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_SIZE],
                                 "size %g x %g is smaller than one %g-unit cell", h->size_w,
                                 h->size_h, h->res);
    }
    h->width = (int32_t)nw;
    h->height = (int32_t)nh;
    st = imoabc_mapio_check_dims(h->width, h->height, path, h->seen[K_SIZE], err);
    if (st != IMOABC_OK) {
        return st;
    }
    /* What imoabc_grid_init accepts: a map that probes cleanly must load. */
    if (h->res < IMOABC_MIN_RESOLUTION || h->res > IMOABC_MAX_RESOLUTION) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_RESOLUTION],
                                 "resolution %g is outside [%g, %g] map units", h->res,
                                 IMOABC_MIN_RESOLUTION, IMOABC_MAX_RESOLUTION);
    }
    if (fabs(h->ox) > IMOABC_MAX_ORIGIN || fabs(h->oy) > IMOABC_MAX_ORIGIN) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_ORIGIN],
                                 "origin (%g, %g) is beyond %g map units", h->ox, h->oy,
                                 IMOABC_MAX_ORIGIN);
    }
    if (h->seen[K_START] != 0 && !point_in_map(h, h->start)) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_START],
                                 "start (%g, %g) lies outside the map [%g, %g] x [%g, %g]",
                                 h->start.x, h->start.y, h->ox, h->ox + h->size_w, h->oy,
                                 h->oy + h->size_h);
    }
    if (h->seen[K_GOAL] != 0 && !point_in_map(h, h->goal)) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_GOAL],
                                 "goal (%g, %g) lies outside the map [%g, %g] x [%g, %g]",
                                 h->goal.x, h->goal.y, h->ox, h->ox + h->size_w, h->oy,
                                 h->oy + h->size_h);
    }
    if (h->seen[K_NADIR] != 0 && h->seen[K_START] != 0 && h->seen[K_GOAL] != 0) {
        double ideal = hypot(h->goal.x - h->start.x, h->goal.y - h->start.y);
        if (!imoabc_nadir_usable(h->nadir, ideal)) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, h->seen[K_NADIR],
                                     "nadir length %g is not above the ideal length |ST| = %g",
                                     h->nadir.length, ideal);
        }
    }
    if (h->inf_radius_form) {
        st = imoabc_inflation_from_radius(&h->inf, h->inf_radius, h->inf_decay, h->inf_peak,
                                          h->res);
        if (st != IMOABC_OK) {
            return imoabc_error_fail(
                err, st == IMOABC_ERR_CAPACITY ? st : IMOABC_ERR_PARSE, path,
                h->seen[K_INFLATION],
                st == IMOABC_ERR_CAPACITY
                    ? "inflation-radius needs more than %d layers at this resolution"
                    : "inflation-radius: values rejected (limit %d layers)",
                IMOABC_MAX_INFLATION_LAYERS);
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t read_header(const char *path, native_hdr_t *h, imoabc_map_error_t *err)
{
    imoabc_status_t st;

    memset(h, 0, sizeof *h);
    imoabc_inflation_default(&h->inf);
    st = run_pass(path, h, 1, NULL, err);
    if (st != IMOABC_OK) {
        return st;
    }
    return finish_header(path, h, err);
}

imoabc_status_t imoabc_mapio_native_probe(const char *path, imoabc_map_info_t *info,
                                          imoabc_map_error_t *err)
{
    native_hdr_t h;
    imoabc_status_t st;

    st = read_header(path, &h, err);
    if (st == IMOABC_OK) {
        st = run_pass(path, &h, 2, NULL, err);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    info->width = h.width;
    info->height = h.height;
    info->resolution = h.res;
    info->origin_x = h.ox;
    info->origin_y = h.oy;
    info->has_start = h.seen[K_START] != 0;
    info->has_goal = h.seen[K_GOAL] != 0;
    info->has_nadir = h.seen[K_NADIR] != 0;
    info->start = h.start;
    info->goal = h.goal;
    info->nadir = h.nadir;
    info->inflation = h.inf;
    if (h.seen[K_NAME] != 0) {
        memcpy(info->name, h.name, sizeof info->name);
    }
    return IMOABC_OK;
}

static int same(double a, double b)
{
    return fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b)));
}

imoabc_status_t imoabc_mapio_native_load(const char *path, const imoabc_map_info_t *info,
                                         imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    native_hdr_t h;
    imoabc_status_t st;

    (void)info;
    st = read_header(path, &h, err);
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_mapio_check_grid(grid, h.width, h.height, path, err);
    if (st != IMOABC_OK) {
        return st;
    }
    /* Obstacles are in world units: the grid must sit where the file says. */
    if (!same(grid->resolution, h.res) || !same(grid->origin_x, h.ox) ||
        !same(grid->origin_y, h.oy)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "grid resolution/origin (%g; %g, %g) differ from the map's "
                                 "(%g; %g, %g)",
                                 grid->resolution, grid->origin_x, grid->origin_y, h.res, h.ox,
                                 h.oy);
    }
    return run_pass(path, &h, 2, grid, err);
}
