/*
 * track-report - how the robot followed its path in an LCM demo log
 * (apps/lcm-demo.sh; make bench-track, docs/bench/tracking.md).
 *
 * Reads the log's robot states, wheel commands, Pareto sets and planner
 * statuses and measures, between the first non-zero wheel command and the
 * planner's EVENT_GOAL_REACHED:
 *   time_s      the time to the goal;
 *   stops       how often the robot came to rest (|v| < 5 mm/s after
 *               moving faster than 5 cm/s) more than 5 cm from the goal;
 *   acc_peak,   the largest and the 95th percentile change of a wheel
 *   acc_p95     command between consecutive commands, per control period
 *               (rad/s^2; the command is what the tracker bounds);
 *   xte_mean,   the robot's distance (P) from the path it was told to
 *   xte_p95,    follow, in mm: the followed member (follow_index) of the
 *   xte_max     latest Pareto set: its curve when the set carries curves
 *               (straight pieces and arcs of the samples' curvature), else
 *               its polyline. Measured here from the poses, not taken from
 *               the tracker.
 *   driven_m    the distance P travelled, and path_m the length of the
 *               path it was told to follow last (curve or polyline);
 *   kept        that curve's kept corners (0 for a polyline).
 * One line "key=value ..." on stdout. --csv writes the time series (t_s,
 * w1, w2: the wheel speeds the robot state measures, v_m_s, xte_mm); --png
 * draws w1 and w2 and the cross-track error against time.
 *
 *   track-report --lcm-log FILE [--map-unit-m M] [--control-hz HZ]
 *                [--csv FILE] [--png FILE] [--title TEXT] [--width PX]
 * Exit status: 0, 1 when the log cannot be read or holds no run, 2 usage.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/kinematics.h"
#include "imoabc/render.h"
#include "lcm/followed.h"
#include "lcm/logread.h"
#include "lcm/wire.h"

#include "imoabc_pareto_set_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

#define MAX_ROWS 2000000L
#define MAX_PATH_PTS 65536
#define MAX_PAYLOAD ((size_t)64 << 20)

typedef struct {
    double t_s, x, y, v, w, xte; /* map units; xte metres, NaN when no path */
    double w1, w2;               /* measured wheel speeds, rad/s */
} state_row_t;

typedef struct {
    double t_s, w1, w2;
} wheel_row_t;

typedef struct {
    const char *log, *csv, *png, *title;
    double map_unit_m, control_hz;
    int width;
} opts_t;

static struct {
    state_row_t *st;
    long n_st, cap_st;
    wheel_row_t *wh;
    long n_wh, cap_wh;
    double px[MAX_PATH_PTS], py[MAX_PATH_PTS], pk[MAX_PATH_PTS];
    imoabc_followed_t path; /* over px, py, pk: the member last told to follow */
    double t_goal;
    double t_first; /* the log's first event, for relative times */
} g;

static int grow(void **p, long *cap, long n, size_t elem)
{
    void *q;
    long c;

    if (n < *cap) {
        return 0;
    }
    c = *cap > 0 ? *cap * 2 : 4096;
    if (c > MAX_ROWS) {
        return -1;
    }
    q = realloc(*p, elem * (size_t)c);
    if (q == NULL) {
        return -1;
    }
    *p = q;
    *cap = c;
    return 0;
}

static void on_set(const imoabc_pareto_set_t *m)
{
    (void)imoabc_followed_from_set(&g.path, m);
}

/* One event of the log; -1 on a payload that does not decode. */
static int on_event(const imoabc_log_event_t *ev, const uint8_t *data, const opts_t *o)
{
    double t = (double)ev->timestamp * 1e-6;

    if (g.t_first < 0.0) {
        g.t_first = t;
    }
    if (strcmp(ev->channel, "IMOABC_ROBOT_STATE") == 0) {
        imoabc_robot_state_t m;
        state_row_t *r;
        if (imoabc_robot_state_t_decode(data, 0, ev->datalen, &m) < 0 ||
            grow((void **)&g.st, &g.cap_st, g.n_st, sizeof *g.st) != 0) {
            return -1;
        }
        r = &g.st[g.n_st++];
        r->t_s = t;
        r->x = m.x;
        r->y = m.y;
        r->v = m.v;
        r->w = m.w;
        r->w1 = m.w1;
        r->w2 = m.w2;
        r->xte = imoabc_followed_distance(&g.path, m.x, m.y) * o->map_unit_m;
    } else if (strcmp(ev->channel, "IMOABC_WHEEL_SPEEDS") == 0) {
        imoabc_wheel_speeds_t m;
        if (imoabc_wheel_speeds_t_decode(data, 0, ev->datalen, &m) < 0 ||
            grow((void **)&g.wh, &g.cap_wh, g.n_wh, sizeof *g.wh) != 0) {
            return -1;
        }
        g.wh[g.n_wh].t_s = t;
        g.wh[g.n_wh].w1 = m.w1;
        g.wh[g.n_wh].w2 = m.w2;
        g.n_wh++;
    } else if (strcmp(ev->channel, "IMOABC_PARETO_SET") == 0) {
        imoabc_pareto_set_t m;
        if (imoabc_pareto_set_t_decode(data, 0, ev->datalen, &m) < 0) {
            return -1;
        }
        on_set(&m);
        imoabc_pareto_set_t_decode_cleanup(&m);
    } else if (strcmp(ev->channel, "IMOABC_PLANNER_STATUS") == 0) {
        imoabc_planner_status_t m;
        if (imoabc_planner_status_t_decode(data, 0, ev->datalen, &m) < 0) {
            return -1;
        }
        if (m.event == IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED && g.t_goal < 0.0) {
            g.t_goal = t;
        }
        imoabc_planner_status_t_decode_cleanup(&m);
    }
    return 0;
}

static int read_log(const opts_t *o)
{
    static imoabc_log_reader_t log;
    imoabc_log_event_t ev;
    imoabc_error_t err;
    const uint8_t *data;
    long k;
    int got = 0, rc = 0;

    if (imoabc_log_open(&log, o->log, MAX_PAYLOAD, &err) != IMOABC_OK) {
        fprintf(stderr, "track-report: %s: %s\n", o->log, err.reason);
        return -1;
    }
    for (k = 0; k < 100000000L && rc == 0; ++k) {
        got = imoabc_log_next(&log, &ev, &err);
        if (got <= 0) {
            break;
        }
        if (imoabc_log_data(&log, &data, &err) != IMOABC_OK) {
            rc = -1;
        } else if (on_event(&ev, data, o) != 0) {
            fprintf(stderr, "track-report: %s: event %lld on %s does not decode\n", o->log,
                    (long long)ev.eventnum, ev.channel);
            rc = -1;
        }
    }
    if (rc == 0 && got < 0) {
        fprintf(stderr, "track-report: %s: %s\n", o->log, err.reason);
        rc = -1;
    }
    imoabc_log_close(&log);
    return rc;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The q-quantile (0..1) of v[0..n) (sorted in place), NaN for n = 0. */
static double quantile(double *v, long n, double q)
{
    long i;

    if (n <= 0) {
        return NAN;
    }
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    i = (long)ceil(q * (double)n) - 1;
    return v[i < 0 ? 0 : i >= n ? n - 1 : i];
}

static int write_outputs(const opts_t *o, double t0, double t1)
{
    FILE *f = NULL;
    double *buf;
    long i, n = 0;
    int rc = 0;

    buf = (double *)malloc(sizeof *buf * (size_t)(g.n_st > 0 ? g.n_st : 1) * 5u);
    if (buf == NULL) {
        return -1;
    }
    if (o->csv != NULL && (f = fopen(o->csv, "w")) == NULL) {
        fprintf(stderr, "track-report: cannot write %s\n", o->csv);
        free(buf);
        return -1;
    }
    if (f != NULL) {
        fprintf(f, "t_s,w1_rad_s,w2_rad_s,v_m_s,xte_mm\n");
    }
    for (i = 0; i < g.n_st; ++i) {
        const state_row_t *r = &g.st[i];
        double w1 = r->w1, w2 = r->w2; /* as the robot measured them */
        if (r->t_s < t0 || r->t_s > t1) {
            continue;
        }
        buf[n] = r->t_s - t0;
        buf[g.n_st + n] = w1;
        buf[2 * g.n_st + n] = w2;
        buf[3 * g.n_st + n] = isfinite(r->xte) ? r->xte * 1000.0 : 0.0;
        if (f != NULL) {
            fprintf(f, "%.3f,%.4f,%.4f,%.4f,%.3f\n", buf[n], w1, w2, r->v * o->map_unit_m,
                    buf[3 * g.n_st + n]);
        }
        n++;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = -1;
    }
    if (o->png != NULL && n >= 2) {
        imoabc_line_series_t wheels[2] = {{"w1 (right wheel)", buf, buf + g.n_st, (int32_t)n},
                                          {"w2 (left wheel)", buf, buf + 2 * g.n_st, (int32_t)n}};
        imoabc_line_series_t xte[1] = {{"distance from the path", buf, buf + 3 * g.n_st,
                                        (int32_t)n}};
        imoabc_line_panel_t panels[2] = {
            {o->title, "time (s)", "wheel speed (rad/s)", wheels, 2},
            {NULL, "time (s)", "cross-track error (mm)", xte, 1}};
        imoabc_error_t err;
        if (imoabc_render_lines_png(o->png, panels, 2, o->width, &err) != IMOABC_OK) {
            fprintf(stderr, "track-report: %s: %s\n", o->png, err.reason);
            rc = -1;
        }
    }
    free(buf);
    return rc;
}

/* A number that is all of s, finite; 0 when it is not one. */
static int number(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);

    if (end == s || *end != '\0' || !isfinite(v)) {
        return 0;
    }
    *out = v;
    return 1;
}

static int parse(int argc, char **argv, opts_t *o)
{
    double width = 900.0;

    int i;

    memset(o, 0, sizeof *o);
    o->map_unit_m = 0.01;
    o->control_hz = 20.0;
    o->width = 900;
    o->title = "";
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (v == NULL) {
            return -1;
        }
        if (strcmp(a, "--lcm-log") == 0) {
            o->log = v;
        } else if (strcmp(a, "--csv") == 0) {
            o->csv = v;
        } else if (strcmp(a, "--png") == 0) {
            o->png = v;
        } else if (strcmp(a, "--title") == 0) {
            o->title = v;
        } else if (strcmp(a, "--map-unit-m") == 0) {
            if (!number(v, &o->map_unit_m)) {
                return -1;
            }
        } else if (strcmp(a, "--control-hz") == 0) {
            if (!number(v, &o->control_hz)) {
                return -1;
            }
        } else if (strcmp(a, "--width") == 0) {
            if (!number(v, &width) || width < 100.0 || width > 8000.0) {
                return -1;
            }
            o->width = (int)width;
        } else {
            return -1;
        }
        ++i;
    }
    return o->log != NULL && o->map_unit_m > 0.0 && o->control_hz > 0.0 ? 0 : -1;
}

int main(int argc, char **argv)
{
    opts_t o;
    double t0 = -1.0, t1, gx, gy, *acc, *xte;
    long i, na = 0, nx = 0;
    int stops = 0, moving = 0;
    double driven = 0.0, path_len = 0.0;

    if (parse(argc, argv, &o) != 0) {
        fprintf(stderr, "usage: track-report --lcm-log FILE [--map-unit-m M] [--control-hz HZ] "
                        "[--csv FILE] [--png FILE] [--title TEXT] [--width PX]\n");
        return 2;
    }
    g.t_goal = -1.0;
    imoabc_followed_init(&g.path, g.px, g.py, g.pk, MAX_PATH_PTS);
    g.t_first = -1.0;
    if (read_log(&o) != 0) {
        return 1;
    }
    for (i = 0; i < g.n_wh; ++i) {
        if (g.wh[i].w1 != 0.0 || g.wh[i].w2 != 0.0) {
            t0 = g.wh[i].t_s;
            break;
        }
    }
    if (t0 < 0.0 || g.path.n < 2) {
        fprintf(stderr, "track-report: %s: the robot never drove a path\n", o.log);
        return 1;
    }
    t1 = g.t_goal >= 0.0 ? g.t_goal : g.wh[g.n_wh - 1].t_s;
    gx = g.px[g.path.n - 1];
    gy = g.py[g.path.n - 1];
    acc = (double *)malloc(sizeof *acc * (size_t)(g.n_wh + g.n_st + 1));
    if (acc == NULL) {
        return 1;
    }
    xte = acc + g.n_wh;
    for (i = 1; i < g.n_wh; ++i) {
        if (g.wh[i].t_s >= t0 && g.wh[i].t_s <= t1) {
            acc[na++] = fmax(fabs(g.wh[i].w1 - g.wh[i - 1].w1), fabs(g.wh[i].w2 - g.wh[i - 1].w2)) *
                        o.control_hz;
        }
    }
    for (i = 0; i < g.n_st; ++i) {
        const state_row_t *r = &g.st[i];
        double v = fabs(r->v) * o.map_unit_m;
        if (r->t_s < t0 || r->t_s > t1) {
            continue;
        }
        if (isfinite(r->xte)) {
            xte[nx++] = r->xte * 1000.0;
        }
        if (i > 0 && g.st[i - 1].t_s >= t0) {
            driven += hypot(r->x - g.st[i - 1].x, r->y - g.st[i - 1].y) * o.map_unit_m;
        }
        if (v > 0.05) {
            moving = 1;
        } else if (moving && v < 0.005 && hypot(r->x - gx, r->y - gy) * o.map_unit_m > 0.05) {
            stops++;
            moving = 0;
        }
    }
    path_len = imoabc_followed_length(&g.path) * o.map_unit_m;
    {
        double sum = 0.0, peak = 0.0, xmax = 0.0;
        for (i = 0; i < na; ++i) {
            peak = fmax(peak, acc[i]);
        }
        for (i = 0; i < nx; ++i) {
            sum += xte[i];
            xmax = fmax(xmax, xte[i]);
        }
        printf("reached=%d time_s=%.2f stops=%d acc_peak=%.1f acc_p95=%.1f xte_mean=%.2f "
               "xte_p95=%.2f xte_max=%.2f path_points=%d driven_m=%.3f path_m=%.3f kept=%d\n",
               g.t_goal >= 0.0, t1 - t0, stops, peak, quantile(acc, na, 0.95),
               nx > 0 ? sum / (double)nx : NAN, quantile(xte, nx, 0.95), xmax, (int)g.path.n,
               driven, path_len, (int)g.path.kept);
    }
    free(acc);
    if (write_outputs(&o, t0, t1) != 0) {
        return 1;
    }
    free(g.st);
    free(g.wh);
    return 0;
}
