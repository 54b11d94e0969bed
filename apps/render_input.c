/*
 * apps/render_input.c - what imoabc-render draws from (apps/render_app.h):
 * the map file, the LCM log (its map, the robot's states, a Pareto set) and
 * the CSV files, loaded into a state_t with the bounds of render_app.h.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_robot_state_t.h"
#include "lcm/convert.h"
#include "lcm/logread.h"
#include "lcm/wire.h"

#include "render_app.h"

void state_free(state_t *s)
{
    int32_t i;
    free(s->grid_buf);
    free(s->paths);
    free(s->poses);
    free(s->trk);
    free(s->followed_buf);
    for (i = 0; i < IMOABC_RENDER_MAX_SERIES; i++) {
        free(s->front[i]);
        free(s->hv[i]);
    }
}

int load_map(const options_t *o, state_t *s)
{
    imoabc_map_error_t me;
    char msg[512];
    size_t n;
    imoabc_status_t st = imoabc_map_probe(o->map_path, &s->info, &me);
    if (st == IMOABC_OK) {
        n = imoabc_grid_size(s->info.width, s->info.height);
        if (n == 0) {
            fprintf(stderr, PROG ": %s: %dx%d cells exceed the grid capacity\n", o->map_path,
                    (int)s->info.width, (int)s->info.height);
            return -1;
        }
        s->grid_buf = malloc(n);
        if (s->grid_buf == NULL) {
            fprintf(stderr, PROG ": %s: out of memory for the grid\n", o->map_path);
            return -1;
        }
        st = imoabc_grid_init(&s->grid, s->info.width, s->info.height, s->info.resolution,
                              s->info.origin_x, s->info.origin_y, s->grid_buf, n);
        if (st == IMOABC_OK) {
            st = imoabc_map_load(o->map_path, &s->info, &s->grid, &me);
        } else {
            fprintf(stderr, PROG ": %s: grid: %s\n", o->map_path, imoabc_status_str(st));
            return -1;
        }
    }
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&me, msg, (int32_t)sizeof msg);
        fprintf(stderr, PROG ": %s\n", msg);
        return -1;
    }
    s->has_grid = s->has_info = 1;
    s->has_start = s->info.has_start;
    s->has_goal = s->info.has_goal;
    s->start = s->info.start;
    s->goal = s->info.goal;
    s->map_has_nadir = s->info.has_nadir;
    s->map_nadir = s->info.nadir;
    (void)snprintf(s->map_name, sizeof s->map_name, "%s", s->info.name);
    return 0;
}

/* ---- LCM log ---- */

/* An event skipped as malformed: counted, the first one's reason kept.
 * Returns 1, what the log_* readers return for it. */
static int malformed(state_t *s, const imoabc_log_event_t *ev, const char *why)
{
    if (s->malformed++ == 0) {
        (void)snprintf(s->first_malformed, sizeof s->first_malformed,
                       "event %lld on %.64s, byte %lld: %.120s", (long long)ev->eventnum,
                       ev->channel, (long long)ev->offset, why);
    }
    return 1;
}

/* The log_* readers: 0 read, 1 skipped as malformed (counted), -1 the
 * log cannot be drawn (capacity, memory; said on stderr). */
static int log_map(state_t *s, const imoabc_log_event_t *ev, const uint8_t *data,
                   const char *path)
{
    imoabc_occupancy_map_t m;
    imoabc_lcm_verdict_t v;
    size_t n;
    (void)path;
    if (imoabc_occupancy_map_t_decode(data, 0, ev->datalen, &m) < 0) {
        return malformed(s, ev, "the map does not decode");
    }
    if (imoabc_lcm_map_check(&m, IMOABC_MAX_CELLS, &v) != IMOABC_OK) {
        imoabc_occupancy_map_t_decode_cleanup(&m);
        return malformed(s, ev, v.err.reason);
    }
    free(s->grid_buf);
    n = imoabc_grid_size(m.width, m.height);
    s->grid_buf = n > 0 ? malloc(n) : NULL;
    if (s->grid_buf == NULL ||
        imoabc_lcm_map_to_grid(&m, &s->grid, s->grid_buf, n) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: event %lld: map of %dx%d cells cannot be built\n", path,
                (long long)ev->eventnum, (int)m.width, (int)m.height);
        imoabc_occupancy_map_t_decode_cleanup(&m);
        s->has_grid = 0;
        return -1;
    }
    s->has_grid = 1;
    s->map_unit_m = m.unit_m;
    s->map_has_nadir = m.has_nadir != 0;
    s->map_nadir.length = m.nadir_length;
    s->map_nadir.safety = m.nadir_safety;
    (void)snprintf(s->map_name, sizeof s->map_name, "%s", m.name != NULL ? m.name : "");
    imoabc_occupancy_map_t_decode_cleanup(&m);
    return 0;
}

static int log_pareto(state_t *s, const options_t *o, const imoabc_log_event_t *ev,
                      const uint8_t *data, const char *path)
{
    imoabc_pareto_set_t m;
    int32_t i;
    if (imoabc_pareto_set_t_decode(data, 0, ev->datalen, &m) < 0) {
        return malformed(s, ev, "the Pareto set does not decode");
    }
    /* Every set names the path followed from then on (the tracking plot);
     * one too long to hold leaves the last. */
    if (s->followed_buf != NULL) {
        (void)imoabc_followed_from_set(&s->followed, &m);
    }
    if (s->log_has_set && !o->last_set) {
        imoabc_pareto_set_t_decode_cleanup(&m);
        return 0;
    }
    /* Empty sets (no path found) are not drawn. */
    if (m.num_paths > 0) {
        if (m.num_paths > MAX_PATHS) {
            fprintf(stderr, PROG ": %s: event %lld: %d paths, at most %d\n", path,
                    (long long)ev->eventnum, (int)m.num_paths, MAX_PATHS);
            imoabc_pareto_set_t_decode_cleanup(&m);
            return -1;
        }
        for (i = 0; i < m.num_paths; i++) {
            if (imoabc_lcm_path_from_msg(&m.paths[i], &s->paths[i]) != IMOABC_OK) {
                imoabc_pareto_set_t_decode_cleanup(&m);
                return malformed(s, ev, "a path of the set is malformed");
            }
        }
        s->n_paths = m.num_paths;
        s->knee = (m.knee_index >= 0 && m.knee_index < m.num_paths) ? m.knee_index : -1;
        s->log_has_set = 1;
        s->log_ideal.length = m.ideal_length;
        s->log_ideal.safety = m.ideal_safety;
        s->log_nadir.length = m.nadir_length;
        s->log_nadir.safety = m.nadir_safety;
    }
    imoabc_pareto_set_t_decode_cleanup(&m);
    return 0;
}

static int log_state(state_t *s, const imoabc_log_event_t *ev, const uint8_t *data,
                     const char *path)
{
    imoabc_robot_state_t m;
    imoabc_lcm_verdict_t v;
    if (imoabc_robot_state_t_decode(data, 0, ev->datalen, &m) < 0) {
        return malformed(s, ev, "the robot state does not decode");
    }
    if (imoabc_lcm_state_check(&m, &v) != IMOABC_OK) {
        return malformed(s, ev, v.err.reason);
    }
    if (s->n_poses == s->cap_poses) {
        long cap = s->cap_poses > 0 ? s->cap_poses * 2 : 4096;
        imoabc_pose_t *p;
        if (cap > MAX_POSES) {
            cap = MAX_POSES;
        }
        if (s->n_poses >= cap) {
            fprintf(stderr, PROG ": %s: more than %ld robot states\n", path, MAX_POSES);
            return -1;
        }
        p = realloc(s->poses, sizeof *p * (size_t)cap);
        if (p == NULL) {
            fprintf(stderr, PROG ": %s: out of memory for the trajectory\n", path);
            return -1;
        }
        s->poses = p;
        if (s->followed_buf != NULL) {
            double *t = realloc(s->trk, sizeof *t * 4u * (size_t)cap);
            if (t == NULL) {
                fprintf(stderr, PROG ": %s: out of memory for the tracking plot\n", path);
                return -1;
            }
            s->trk = t;
        }
        s->cap_poses = cap;
    }
    if (s->followed_buf != NULL) {
        double *r = s->trk + 4 * s->n_trk++;
        if (s->n_trk == 1) {
            s->trk_t0_us = ev->timestamp;
        }
        r[0] = (double)(ev->timestamp - s->trk_t0_us) * 1e-6;
        r[1] = m.w1;
        r[2] = m.w2;
        r[3] = imoabc_followed_distance(&s->followed, m.x, m.y);
    }
    s->poses[s->n_poses].x = m.x;
    s->poses[s->n_poses].y = m.y;
    s->poses[s->n_poses].theta_rad = m.theta;
    s->n_poses++;
    return 0;
}

/* The log through src/lcm/logread.h: every length checked against the
 * file before anything is allocated, one payload in memory at a time.
 * Damaged stretches are skipped and reported with their count, and so are
 * payloads that frame but are not the message of their channel, or hold
 * values out of range: one bad message does not cost the run's image. */
int read_log(const options_t *o, state_t *s)
{
    static imoabc_log_reader_t log;
    imoabc_log_event_t ev;
    const uint8_t *data;
    long k;
    int rc = 0, got = 0;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];
    if (o->tracking_png != NULL || o->tracking_csv != NULL) {
        s->followed_buf = malloc(sizeof *s->followed_buf * 3u * MAX_FOLLOWED_POINTS);
        if (s->followed_buf == NULL) {
            fprintf(stderr, PROG ": out of memory\n");
            return -1;
        }
        imoabc_followed_init(&s->followed, s->followed_buf, s->followed_buf + MAX_FOLLOWED_POINTS,
                             s->followed_buf + 2 * MAX_FOLLOWED_POINTS, MAX_FOLLOWED_POINTS);
    }
    if (imoabc_log_open(&log, o->lcm_log, LOG_MAX_PAYLOAD, &err) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
        return -1;
    }
    for (k = 0; k < MAX_LOG_EVENTS && rc == 0; k++) {
        imoabc_wire_type_t type;
        int is_map, is_state, is_pareto;
        got = imoabc_log_next(&log, &ev, &err);
        if (got <= 0) {
            break;
        }
        is_map = o->map_path == NULL && strcmp(ev.channel, o->ch_map) == 0;
        is_state = strcmp(ev.channel, o->ch_state) == 0;
        is_pareto = strcmp(ev.channel, o->ch_pareto) == 0;
        if (!is_map && !is_state && !is_pareto) {
            continue;
        }
        type = is_map ? IMOABC_WIRE_OCCUPANCY_MAP
                      : is_state ? IMOABC_WIRE_ROBOT_STATE : IMOABC_WIRE_PARETO_SET;
        /* Walk the payload before the generated decoder trusts its counts. */
        /* The event's own place comes between file and reason. */
        if (imoabc_log_data(&log, &data, &err) != IMOABC_OK) {
            fprintf(stderr, PROG ": %s: event %lld on %s (byte %lld): %s\n", o->lcm_log,
                    (long long)ev.eventnum, ev.channel, (long long)ev.offset, err.reason);
            rc = -1;
        } else if (imoabc_wire_check(type, data, (size_t)ev.datalen, &err) != IMOABC_OK) {
            (void)malformed(s, &ev, err.reason); /* one bad message does not spoil a run */
        } else {
            rc = is_map ? log_map(s, &ev, data, o->lcm_log)
                        : is_state ? log_state(s, &ev, data, o->lcm_log)
                                   : log_pareto(s, o, &ev, data, o->lcm_log);
            rc = rc > 0 ? 0 : rc;
        }
    }
    if (rc == 0 && got < 0) {
        fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
        rc = -1;
    }
    if (s->malformed > 0) {
        fprintf(stderr,
                PROG ": %s: warning: skipped %ld malformed event%s (the first: %s); drew the "
                     "rest\n",
                o->lcm_log, s->malformed, s->malformed == 1 ? "" : "s", s->first_malformed);
    }
    if (log.skipped > 0) {
        fprintf(stderr,
                PROG ": %s: warning: skipped %lld damaged part%s of the log (%lld bytes; the "
                     "first at byte %lld: %s); read the %lld events around them\n",
                o->lcm_log, (long long)log.skipped, log.skipped == 1 ? "" : "s",
                (long long)log.skipped_bytes, (long long)log.first_skip_at, log.first_skip,
                (long long)log.events);
    }
    imoabc_log_close(&log);
    if (rc == 0 && o->map_path == NULL && !s->has_grid) {
        fprintf(stderr, PROG ": %s: no map on channel %s (give --map)\n", o->lcm_log, o->ch_map);
        rc = -1;
    }
    if (rc == 0 && s->n_poses == 0 && !s->log_has_set) {
        fprintf(stderr, PROG ": %s: no robot state on %s and no Pareto set on %s\n", o->lcm_log,
                o->ch_state, o->ch_pareto);
        rc = -1;
    }
    return rc;
}

/* ---- CSV inputs ---- */

int read_csvs(const options_t *o, state_t *s)
{
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];
    int32_t i, n = 0;
    imoabc_status_t st;
    for (i = 0; i < o->n_fronts; i++) {
        s->front[i] = malloc(sizeof *s->front[i] * MAX_FRONT_POINTS);
        if (s->front[i] == NULL) {
            fprintf(stderr, PROG ": out of memory\n");
            return -1;
        }
        st = imoabc_render_read_front_csv(o->fronts[i].path, s->front[i], MAX_FRONT_POINTS,
                                          &s->front_n[i], &s->front_knee[i], &err);
        if (st != IMOABC_OK) {
            fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
            return -1;
        }
    }
    for (i = 0; i < o->n_hvs; i++) {
        s->hv[i] = malloc(sizeof *s->hv[i] * (size_t)MAX_HV_VALUES);
        if (s->hv[i] == NULL) {
            fprintf(stderr, PROG ": out of memory\n");
            return -1;
        }
        st = imoabc_render_read_hv_csv(o->hvs[i].path, s->hv[i], (int32_t)MAX_HV_VALUES,
                                       &s->hv_runs[i], &s->hv_its[i], &err);
        if (st != IMOABC_OK) {
            fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
            return -1;
        }
    }
    if (o->paths_csv != NULL) {
        st = imoabc_render_read_paths_csv(o->paths_csv, s->paths, MAX_PATHS, &n, &err);
        if (st != IMOABC_OK) {
            fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
            return -1;
        }
        s->n_paths = n;
        s->knee = -1;
        if (o->n_fronts > 0) {
            if (s->front_n[0] != n) {
                fprintf(stderr, PROG ": %s has %d paths but %s has %d solutions\n",
                        o->paths_csv, (int)n, o->fronts[0].path, (int)s->front_n[0]);
                return -1;
            }
            for (i = 0; i < n; i++) {
                s->paths[i].obj = s->front[0][i];
            }
            s->knee = s->front_knee[0];
        }
    }
    return 0;
}

/* ---- outputs ---- */
