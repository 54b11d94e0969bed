/*
 * ros.c - ROS map_server maps: a YAML file (read by ros_yaml.c) naming a
 * PGM image. The image reader takes PGM P5 (8 and 16 bit) and P2.
 *
 * Cell values follow nav2's map_io (loadMapFromFile): shade = pixel/maxval,
 * occ = negate ? shade : 1 - shade; trinary: occ >= occupied_thresh is
 * occupied, occ <= free_thresh is free, the rest unknown (inclusive, as
 * SPEC.md fixes it; nav2 itself compares strictly); scale: the rest is
 * rint(100 (occ - free) / (occ_th - free)) percent; raw: the value is
 * round(255 shade), 0..100 a percentage, above 100 unknown. PGM row 0 is the
 * top of the map, grid row 0 the bottom.
 */
#include <math.h>
#include <string.h>

#include "mapio/mapio_internal.h"
#include "mapio/ros.h"

/* ---- PGM --------------------------------------------------------------- */

typedef struct {
    FILE *fp;
    const char *path;
    int32_t line;     /* 1-based, counted in the header and in P2 data */
    int32_t num_line; /* the line the last number read began on */
    int32_t plain;   /* 1 for P2 */
    int32_t width, height;
    int32_t maxval;
    imoabc_error_t open_err; /* why the image could not be opened */
} pgm_t;

static int is_space(int ch)
{
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\v' || ch == '\f';
}

/* Next decimal number of a PGM header (or P2 data): skips white space and
 * '#' comments and reads at most 10 digits. The white-space character that
 * ends the number is consumed only when consume is set (P5's maxval, after
 * which the raster starts); otherwise it is put back so that a newline is
 * counted to the next line. Returns 0, 1 at end of file, or -1 when
 * malformed (why says how). */
static int pgm_number(pgm_t *g, int64_t *out, int consume, const char **why)
{
    int64_t v = 0;
    int32_t i, digits = 0;
    int ch = EOF;

    /* Skip blanks and comments; bounded by the file (each pass eats one
     * character), capped at the line limit for the comment run. */
    for (i = 0; i < (int32_t)(IMOABC_MAPIO_MAX_LINES); i++) {
        ch = getc(g->fp);
        if (ch == '#') {
            int32_t j;
            for (j = 0; j < IMOABC_MAPIO_LINE_MAX * 16 && ch != '\n' && ch != EOF; j++) {
                ch = getc(g->fp);
            }
            if (ch != '\n' && ch != EOF) {
                *why = "comment line too long";
                return -1;
            }
        }
        if (ch == '\n') {
            g->line++;
            continue;
        }
        if (ch == EOF || !is_space(ch)) {
            break;
        }
    }
    if (ch == EOF) {
        return 1;
    }
    g->num_line = g->line;
    for (i = 0; i < 12; i++) {
        if (ch >= '0' && ch <= '9') {
            if (digits >= 10) {
                *why = "number too long";
                return -1;
            }
            v = v * 10 + (ch - '0');
            digits++;
            ch = getc(g->fp);
            continue;
        }
        break;
    }
    if (digits == 0) {
        *why = "expected a decimal number";
        return -1;
    }
    if (ch == '#') {
        /* A comment may follow a number directly; its newline ends it. */
        for (i = 0; i < IMOABC_MAPIO_LINE_MAX * 16 && ch != '\n' && ch != EOF; i++) {
            ch = getc(g->fp);
        }
        if (ch != '\n' && ch != EOF) {
            *why = "comment line too long";
            return -1;
        }
    }
    if (ch != EOF && !is_space(ch)) {
        *why = "a number must end in white space";
        return -1;
    }
    if (ch == '\n') {
        if (consume) {
            g->line++;
        } else {
            (void)ungetc(ch, g->fp);
        }
    }
    *out = v;
    return 0;
}

static imoabc_status_t pgm_open(pgm_t *g, const char *path, imoabc_map_error_t *err)
{
    int64_t v[3] = {0, 0, 0};
    static const char *const what[3] = {"width", "height", "maxval"};
    int32_t lines[3] = {1, 1, 1};
    int m0, m1;
    int32_t i;
    imoabc_status_t st;

    g->path = path;
    g->line = 1;
    g->fp = imoabc_file_open_regular(path, &g->open_err);
    if (g->fp == NULL) {
        return IMOABC_ERR_IO; /* the caller words this one, with g->open_err */
    }
    m0 = getc(g->fp);
    m1 = getc(g->fp);
    if (m0 != 'P' || (m1 != '2' && m1 != '5')) {
        if (m0 == 'P' && m1 >= '1' && m1 <= '7') {
            return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                                     "netpbm image P%c is not supported: the map image must be "
                                     "a grey PGM (P5 or P2)",
                                     m1);
        }
        return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                                 "not a PGM image (it must start with P5 or P2)");
    }
    g->plain = (m1 == '2');
    for (i = 0; i < 3; i++) {
        const char *why = "";
        int rc = pgm_number(g, &v[i], i == 2 && !g->plain, &why);
        lines[i] = g->num_line;
        if (rc == 1) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, g->line,
                                     "PGM header ends before its %s", what[i]);
        }
        if (rc < 0 && i < 2 && strcmp(why, "number too long") == 0) {
            /* All digits, only too many: a size beyond any capacity. */
            return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, path, lines[i],
                                     "PGM %s has more than 10 digits; this build allows %d a "
                                     "side",
                                     what[i], IMOABC_MAX_GRID_DIM);
        }
        if (rc < 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, lines[i],
                                     "PGM header %s: %s", what[i], why);
        }
    }
    if (v[2] < 1 || v[2] > 65535) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, lines[2],
                                 "PGM maxval %lld is outside 1..65535", (long long)v[2]);
    }
    if (v[0] < 1 || v[1] < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, lines[0],
                                 "PGM image is %lld x %lld pixels: it has none", (long long)v[0],
                                 (long long)v[1]);
    }
    st = imoabc_mapio_check_dims(v[0], v[1], path, lines[0], err);
    if (st != IMOABC_OK) {
        return st;
    }
    g->width = (int32_t)v[0];
    g->height = (int32_t)v[1];
    g->maxval = (int32_t)v[2];
    return IMOABC_OK;
}

static void pgm_close(pgm_t *g)
{
    if (g->fp != NULL) {
        (void)fclose(g->fp);
        g->fp = NULL;
    }
}

/* One pixel, or PARSE/IO when the data ends or is malformed. */
static imoabc_status_t pgm_pixel(pgm_t *g, int64_t done, int32_t *out, imoabc_map_error_t *err)
{
    int64_t total = (int64_t)g->width * g->height;
    int64_t v = 0;

    if (g->plain) {
        const char *why = "";
        int rc = pgm_number(g, &v, 0, &why);
        if (rc < 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, g->line,
                                     "P2 pixel %lld: %s", (long long)done, why);
        }
        if (rc == 1) {
            /* At the end of the file: cite the line of the last number read,
             * not the line count past the final newline. */
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, g->num_line,
                                     "PGM data truncated: %lld of %lld pixels", (long long)done,
                                     (long long)total);
        }
    } else {
        int hi = getc(g->fp);
        int lo = 0;
        if (hi != EOF && g->maxval > 255) {
            lo = getc(g->fp);
        }
        if (hi == EOF || lo == EOF) {
            if (ferror(g->fp)) {
                return imoabc_error_fail(err, IMOABC_ERR_IO, g->path, 0, "read error");
            }
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, 0,
                                     "PGM data truncated: %lld of %lld pixels", (long long)done,
                                     (long long)total);
        }
        v = g->maxval > 255 ? ((int64_t)hi << 8) | lo : hi;
    }
    if (v > g->maxval) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, g->plain ? g->line : 0,
                                 "pixel %lld has value %lld above maxval %d", (long long)done,
                                 (long long)v, (int)g->maxval);
    }
    *out = (int32_t)v;
    return IMOABC_OK;
}

/* A row of pixels into px[0 .. width), width <= IMOABC_MAX_GRID_DIM: a P5 row in one read (a pixel at a
 * time through getc was a fifth of loading a large map), a P2 row a number
 * at a time; PARSE/IO as pgm_pixel, with the same counts and values. */
static imoabc_status_t pgm_row(pgm_t *g, int32_t row, int32_t *px, imoabc_map_error_t *err)
{
    unsigned char buf[2 * IMOABC_MAX_GRID_DIM];
    int64_t done = (int64_t)row * g->width;
    size_t bpp = g->maxval > 255 ? 2u : 1u, want = (size_t)g->width * bpp, got;
    int32_t col;

    if (g->width > IMOABC_MAX_GRID_DIM) {
        /* pgm_open's imoabc_mapio_check_dims refused it already. */
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, g->path, 0,
                                 "PGM row of %d pixels; this build allows %d", (int)g->width,
                                 IMOABC_MAX_GRID_DIM);
    }
    if (g->plain) {
        for (col = 0; col < g->width; col++) {
            imoabc_status_t st = pgm_pixel(g, done + col, &px[col], err);
            if (st != IMOABC_OK) {
                return st;
            }
        }
        return IMOABC_OK;
    }
    got = fread(buf, 1, want, g->fp);
    if (got < want) {
        if (ferror(g->fp)) {
            return imoabc_error_fail(err, IMOABC_ERR_IO, g->path, 0, "read error");
        }
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, 0,
                                 "PGM data truncated: %lld of %lld pixels",
                                 (long long)done + (long long)(got / bpp),
                                 (long long)g->width * (long long)g->height);
    }
    for (col = 0; col < g->width; col++) {
        int32_t v = bpp == 2u ? ((int32_t)buf[2 * col] << 8) | (int32_t)buf[2 * col + 1]
                              : (int32_t)buf[col];
        if (v > g->maxval) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, g->path, 0,
                                     "pixel %lld has value %lld above maxval %d",
                                     (long long)done + (long long)col, (long long)v,
                                     (int)g->maxval);
        }
        px[col] = v;
    }
    return IMOABC_OK;
}

/* What one pixel means: blocked, or traversable with an occupancy. */
static void classify(const ros_yaml_t *y, const imoabc_map_info_t *info, int32_t pixel,
                     int32_t maxval, int32_t *blocked, float *occ_out)
{
    double shade = (double)pixel / (double)maxval;
    /* One division of integers, not 1 - shade: a pixel exactly on a
     * threshold (3 / 10 against free_thresh 0.3) then compares equal, as
     * both are the double nearest the same fraction. */
    double occ = (double)(y->negate ? pixel : maxval - pixel) / (double)maxval;
    int unknown = 0;

    *blocked = 0;
    *occ_out = 0.0f;
    if (y->mode == ROS_RAW) {
        double value = floor(shade * 255.0 + 0.5);
        if (value > 100.0) {
            unknown = 1;
        } else if (value >= 100.0) {
            *blocked = 1; /* 100 is lethal to a costmap */
        } else {
            *occ_out = (float)(value / 100.0);
        }
    } else if (occ >= y->occupied_thresh) {
        *blocked = 1;
    } else if (occ <= y->free_thresh) {
        *occ_out = 0.0f;
    } else if (y->mode == ROS_SCALE) {
        double pct = rint((occ - y->free_thresh) / (y->occupied_thresh - y->free_thresh) * 100.0);
        if (pct >= 100.0) {
            *blocked = 1;
        } else {
            *occ_out = (float)(pct / 100.0);
        }
    } else {
        unknown = 1;
    }
    if (unknown) {
        if (info->unknown_policy == IMOABC_UNKNOWN_COST) {
            *occ_out = info->unknown_cost;
        } else {
            *blocked = 1;
        }
    }
    if (*blocked) {
        *occ_out = 1.0f;
    }
}

/* Build the image path: relative names are relative to the YAML's folder. */
static imoabc_status_t image_path(const char *yaml_path, const ros_yaml_t *y, char *out,
                                  size_t out_len, imoabc_map_error_t *err)
{
    const char *slash = strrchr(yaml_path, '/');
    size_t dir_len = (slash == NULL || y->image[0] == '/') ? 0 : (size_t)(slash - yaml_path) + 1;
    size_t img_len = strlen(y->image);

    if (dir_len + img_len + 1 > out_len) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, yaml_path, y->seen[Y_IMAGE],
                                 "image path longer than %d characters",
                                 (int)(out_len - 1));
    }
    memcpy(out, yaml_path, dir_len);
    memcpy(out + dir_len, y->image, img_len + 1);
    return IMOABC_OK;
}

static imoabc_status_t ros_read(const char *path, const imoabc_map_info_t *info,
                                imoabc_map_info_t *out_info, imoabc_grid_t *grid,
                                imoabc_map_error_t *err)
{
    ros_yaml_t y;
    pgm_t g;
    char img[IMOABC_MAPIO_PATH_MAX];
    int32_t pixels[IMOABC_MAX_GRID_DIM]; /* one row (pgm_open checked the width) */
    struct {
        int32_t blocked;
        float occ;
    } meaning[256];
    imoabc_status_t st;
    int32_t row, col;

    st = imoabc_ros_yaml_read(path, &y, err);
    if (st == IMOABC_OK) {
        st = image_path(path, &y, img, sizeof img, err);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    memset(&g, 0, sizeof g);
    st = pgm_open(&g, img, err);
    if (st != IMOABC_OK) {
        if (g.fp == NULL && st == IMOABC_ERR_IO) {
            st = imoabc_error_fail(err, IMOABC_ERR_IO, img, 0,
                                   "cannot open the map image named on line %d of the YAML: %s",
                                   (int)y.seen[Y_IMAGE], g.open_err.reason);
        }
        pgm_close(&g);
        return st;
    }
    if (out_info != NULL) {
        out_info->width = g.width;
        out_info->height = g.height;
        out_info->resolution = y.resolution;
        out_info->origin_x = y.origin[0];
        out_info->origin_y = y.origin[1];
    }
    if (grid != NULL) {
        st = imoabc_mapio_check_grid(grid, g.width, g.height, img, err);
        if (st == IMOABC_OK &&
            (fabs(grid->resolution - y.resolution) > 1e-12 * y.resolution ||
             fabs(grid->origin_x - y.origin[0]) > 1e-9 * fmax(1.0, fabs(y.origin[0])) ||
             fabs(grid->origin_y - y.origin[1]) > 1e-9 * fmax(1.0, fabs(y.origin[1])))) {
            st = imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                   "grid resolution/origin (%g; %g, %g) differ from the map's "
                                   "(%g; %g, %g)",
                                   grid->resolution, grid->origin_x, grid->origin_y,
                                   y.resolution, y.origin[0], y.origin[1]);
        }
        if (st != IMOABC_OK) {
            pgm_close(&g);
            return st;
        }
    }
    /* What each of the 8-bit values means, worked out once (the same
     * function, so the same answers). */
    if (grid != NULL && g.maxval <= 255) {
        int32_t v;
        for (v = 0; v <= g.maxval; v++) {
            classify(&y, info, v, g.maxval, &meaning[v].blocked, &meaning[v].occ);
        }
    }
    /* Read every pixel even when probing, so that a truncated or corrupt
     * image is found before the caller allocates for it. */
    for (row = 0; row < g.height && st == IMOABC_OK; row++) {
        int32_t cy = g.height - 1 - row; /* PGM row 0 is the top */
        st = pgm_row(&g, row, pixels, err);
        if (st != IMOABC_OK || grid == NULL) {
            continue;
        }
        for (col = 0; col < g.width; col++) {
            int32_t pixel = pixels[col], blocked = 0;
            float occ = 0.0f;
            if (g.maxval <= 255) {
                blocked = meaning[pixel].blocked;
                occ = meaning[pixel].occ;
            } else {
                classify(&y, info, pixel, g.maxval, &blocked, &occ);
            }
            if (blocked || occ > 0.0f) {
                st = imoabc_grid_set_cell(grid, col, cy, occ, blocked);
                if (st != IMOABC_OK) {
                    (void)imoabc_error_fail(err, st, img, 0, "the grid rejected cell (%d, %d)",
                                            (int)col, (int)cy);
                    break;
                }
            }
        }
    }
    pgm_close(&g);
    return st;
}

imoabc_status_t imoabc_mapio_ros_probe(const char *path, imoabc_map_info_t *info,
                                       imoabc_map_error_t *err)
{
    return ros_read(path, info, info, NULL, err);
}

imoabc_status_t imoabc_mapio_ros_load(const char *path, const imoabc_map_info_t *info,
                                      imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    return ros_read(path, info, NULL, grid, err);
}

imoabc_status_t imoabc_mapio_ros_image(const char *path, char *out, size_t out_len,
                                       imoabc_map_error_t *err)
{
    ros_yaml_t y;
    imoabc_status_t st = imoabc_ros_yaml_read(path, &y, err);

    return st != IMOABC_OK ? st : image_path(path, &y, out, out_len, err);
}
