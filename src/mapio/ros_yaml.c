/*
 * ros_yaml.c - the YAML file of a ROS map_server map (see ros.c).
 *
 * A strict subset: flat "key: value" lines, plain or quoted scalars, a
 * one-line flow list for origin, comments, an optional "---" first.
 * Unknown keys are ignored (with anything indented under them).
 */
#include <math.h>
#include <string.h>

#include "mapio/mapio_internal.h"
#include "mapio/ros.h"

static const char *const y_names[Y_COUNT] = {"image",           "resolution",  "origin",
                                             "negate",          "occupied_thresh",
                                             "free_thresh",     "mode"};

typedef struct {
    const char *path;
    int32_t line;
    imoabc_map_error_t *err;
} yctx_t;

static imoabc_status_t ybad(const yctx_t *c, const char *fmt, const char *a)
{
    return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line, fmt, a);
}

static int is_blank(char ch)
{
    return ch == ' ' || ch == '\t';
}

/* Rest of a value after its end: only blanks and a comment may follow. */
static int rest_is_empty(const char *p)
{
    int32_t i;
    for (i = 0; i <= IMOABC_MAPIO_LINE_MAX && is_blank(p[i]); i++) {
    }
    return p[i] == '\0' || p[i] == '#';
}

/* Cut a scalar value in place: quoted, or plain up to " #". Sets *val.
 * Returns 0, or -1 with a reason. */
static int cut_scalar(char *p, char **val, const char **why)
{
    int32_t i;

    if (p[0] == '"' || p[0] == '\'') {
        char q = p[0];
        for (i = 1; i <= IMOABC_MAPIO_LINE_MAX && p[i] != '\0' && p[i] != q; i++) {
            if (q == '"' && p[i] == '\\') {
                *why = "escape sequences in quoted strings are not supported";
                return -1;
            }
        }
        if (p[i] != q) {
            *why = "unterminated quoted string";
            return -1;
        }
        p[i] = '\0';
        if (!rest_is_empty(p + i + 1)) {
            *why = "unexpected text after the quoted string";
            return -1;
        }
        *val = p + 1;
        return 0;
    }
    for (i = 0; i <= IMOABC_MAPIO_LINE_MAX && p[i] != '\0'; i++) {
        if (p[i] == '#' && i > 0 && is_blank(p[i - 1])) {
            break;
        }
    }
    p[i] = '\0';
    while (i > 0 && is_blank(p[i - 1])) {
        p[--i] = '\0';
    }
    *val = p;
    return 0;
}

static imoabc_status_t ynumber(const yctx_t *c, const char *key, const char *s, double *out)
{
    char why[96];
    if (imoabc_mapio_parse_double(s, out, why, sizeof why) != 0) {
        return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line, "%s: %s", key,
                                 why);
    }
    return IMOABC_OK;
}

static imoabc_status_t parse_origin(const yctx_t *c, ros_yaml_t *y, char *p)
{
    char *end = strchr(p, ']');
    int32_t n = 0, i;
    char *item = p + 1;

    if (p[0] != '[') {
        return ybad(c, "%s must be a flow list [x, y, yaw]", "origin");
    }
    if (end == NULL) {
        return ybad(c, "%s: unterminated list (multi-line lists are not supported)",
                    "origin");
    }
    if (!rest_is_empty(end + 1)) {
        return ybad(c, "%s: unexpected text after the list", "origin");
    }
    *end = '\0';
    /* At most 4 items are looked at: a fourth is already an error. */
    for (i = 0; i < 4; i++) {
        char *comma = strchr(item, ',');
        char *s, *e;
        imoabc_status_t st;
        if (comma != NULL) {
            *comma = '\0';
        }
        for (s = item; s < item + IMOABC_MAPIO_LINE_MAX && is_blank(*s); s++) {
        }
        for (e = s + strlen(s); e > s && is_blank(e[-1]); e--) {
        }
        *e = '\0';
        if (*s == '\0' && comma == NULL && n == 0) {
            break; /* "[]" */
        }
        if (n == 3) {
            n++;
            break;
        }
        st = ynumber(c, "origin", s, &y->origin[n]);
        if (st != IMOABC_OK) {
            return st;
        }
        n++;
        if (comma == NULL) {
            break;
        }
        item = comma + 1;
    }
    if (n != 3) {
        return ybad(c, "%s must have 3 elements [x, y, yaw]", "origin");
    }
    if (fabs(y->origin[0]) > IMOABC_MAX_ORIGIN || fabs(y->origin[1]) > IMOABC_MAX_ORIGIN) {
        return ybad(c, "%s x and y must be within 1e12 metres", "origin");
    }
    if (y->origin[2] != 0.0) {
        return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line,
                                 "origin yaw %g rad: rotated maps are not supported, yaw must "
                                 "be 0",
                                 y->origin[2]);
    }
    return IMOABC_OK;
}

static imoabc_status_t yaml_value(const yctx_t *c, ros_yaml_t *y, int32_t k, char *p)
{
    const char *why = NULL;
    char *val = NULL;
    imoabc_status_t st;
    double v = 0.0;

    if (p[0] == '\0' || p[0] == '#') {
        return ybad(c, "'%s' has no value (block values are not supported)", y_names[k]);
    }
    if (k == Y_ORIGIN) {
        return parse_origin(c, y, p);
    }
    if (p[0] == '[' || p[0] == '{') {
        return ybad(c, "'%s' must be a single scalar, not a list or mapping", y_names[k]);
    }
    if (cut_scalar(p, &val, &why) != 0) {
        return imoabc_error_fail(c->err, IMOABC_ERR_PARSE, c->path, c->line, "%s: %s",
                                 y_names[k], why);
    }
    switch (k) {
    case Y_IMAGE:
        if (val[0] == '\0') {
            return ybad(c, "'%s' is empty", "image");
        }
        if (strlen(val) >= sizeof y->image) {
            return ybad(c, "'%s' is too long", "image");
        }
        memcpy(y->image, val, strlen(val) + 1);
        return IMOABC_OK;
    case Y_RESOLUTION:
        st = ynumber(c, "resolution", val, &v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (!(v > 0.0)) {
            return ybad(c, "%s must be positive (metres per cell)", "resolution");
        }
        if (v < IMOABC_MIN_RESOLUTION || v > IMOABC_MAX_RESOLUTION) {
            return ybad(c, "%s must be in [1e-9, 1e9] metres per cell", "resolution");
        }
        y->resolution = v;
        return IMOABC_OK;
    case Y_NEGATE:
        if (strcmp(val, "0") == 0 || strcmp(val, "false") == 0 || strcmp(val, "False") == 0 ||
            strcmp(val, "FALSE") == 0) {
            y->negate = 0;
        } else if (strcmp(val, "1") == 0 || strcmp(val, "true") == 0 ||
                   strcmp(val, "True") == 0 || strcmp(val, "TRUE") == 0) {
            y->negate = 1;
        } else {
            return ybad(c, "negate must be 0, 1, true or false, not '%.40s'", val);
        }
        return IMOABC_OK;
    case Y_OCC:
    case Y_FREE:
        st = ynumber(c, y_names[k], val, &v);
        if (st != IMOABC_OK) {
            return st;
        }
        if (v < 0.0 || v > 1.0) {
            return ybad(c, "%s must lie in [0, 1]", y_names[k]);
        }
        if (k == Y_OCC) {
            y->occupied_thresh = v;
        } else {
            y->free_thresh = v;
        }
        return IMOABC_OK;
    case Y_MODE:
        if (strcmp(val, "trinary") == 0) {
            y->mode = ROS_TRINARY;
        } else if (strcmp(val, "scale") == 0) {
            y->mode = ROS_SCALE;
        } else if (strcmp(val, "raw") == 0) {
            y->mode = ROS_RAW;
        } else {
            return ybad(c, "mode must be trinary, scale or raw, not '%.40s'", val);
        }
        return IMOABC_OK;
    default:
        break;
    }
    return ybad(c, "internal: unhandled key '%s'", y_names[k]);
}

imoabc_status_t imoabc_ros_yaml_read(const char *path, ros_yaml_t *y, imoabc_map_error_t *err)
{
    imoabc_mapio_reader_t r;
    yctx_t c;
    imoabc_status_t st;
    int32_t i, k, last_known = 0, any_key = 0;
    int rc;

    memset(y, 0, sizeof *y);
    y->mode = ROS_TRINARY;
    st = imoabc_mapio_open(&r, path, err);
    if (st != IMOABC_OK) {
        return st;
    }
    c.path = path;
    c.err = err;
    c.line = 0;
    for (i = 0; i <= IMOABC_MAPIO_MAX_LINES; i++) { /* the reader stops at the cap */
        char *p = r.buf;
        char *colon;
        int32_t klen, skip;

        rc = imoabc_mapio_read_line(&r, err);
        if (rc <= 0) {
            st = (imoabc_status_t)rc;
            break;
        }
        c.line = r.line;
        for (k = 0; k < IMOABC_MAPIO_LINE_MAX && is_blank(p[k]); k++) {
        }
        if (p[k] == '\0' || p[k] == '#') {
            continue;
        }
        if (k > 0) {
            /* Indented: part of the previous key's block value. */
            if (last_known) {
                st = ybad(&c, "'%s' must be a one-line value (nested values are not "
                              "supported)",
                          y_names[last_known - 1]);
                break;
            }
            continue;
        }
        if (strncmp(p, "---", 3) == 0 && rest_is_empty(p + 3)) {
            if (any_key) {
                st = ybad(&c, "%s", "a second YAML document is not supported");
                break;
            }
            continue;
        }
        if (strncmp(p, "...", 3) == 0 && rest_is_empty(p + 3)) {
            break; /* end of the document */
        }
        colon = strchr(p, ':');
        if (colon == NULL || colon == p || (colon[1] != '\0' && !is_blank(colon[1]))) {
            st = ybad(&c, "%s", "expected 'key: value'");
            break;
        }
        klen = (int32_t)(colon - p);
        while (klen > 0 && is_blank(p[klen - 1])) {
            klen--; /* "image : x" names the key "image" */
        }
        any_key = 1;
        last_known = 0;
        for (k = 0; k < Y_COUNT; k++) {
            if ((int32_t)strlen(y_names[k]) == klen && strncmp(p, y_names[k], (size_t)klen) == 0) {
                break;
            }
        }
        if (k == Y_COUNT) {
            continue; /* unknown keys are ignored, as map_server does */
        }
        if (y->seen[k] != 0) {
            st = imoabc_error_fail(err, IMOABC_ERR_PARSE, path, c.line,
                                   "duplicate key '%s' (first on line %d)", y_names[k],
                                   (int)y->seen[k]);
            break;
        }
        y->seen[k] = c.line;
        last_known = k + 1;
        p = colon + 1;
        for (skip = 0; skip < IMOABC_MAPIO_LINE_MAX && is_blank(*p); skip++) {
            p++;
        }
        st = yaml_value(&c, y, k, p);
        if (st != IMOABC_OK) {
            break;
        }
    }
    imoabc_mapio_close(&r);
    if (st != IMOABC_OK) {
        return st;
    }
    /* nav2 requires all of these; only mode has a default. */
    for (k = 0; k < Y_COUNT; k++) {
        if (k != Y_MODE && y->seen[k] == 0) {
            return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, 0, "missing key '%s'",
                                     y_names[k]);
        }
    }
    if (!(y->free_thresh < y->occupied_thresh)) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, path, y->seen[Y_OCC],
                                 "free_thresh (%g) must be below occupied_thresh (%g)",
                                 y->free_thresh, y->occupied_thresh);
    }
    return IMOABC_OK;
}
