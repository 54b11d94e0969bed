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

static int log_map(state_t *s, const imoabc_log_event_t *ev, const uint8_t *data,
                   const char *path)
{
    imoabc_occupancy_map_t m;
    imoabc_lcm_verdict_t v;
    size_t n;
    if (imoabc_occupancy_map_t_decode(data, 0, ev->datalen, &m) < 0) {
        fprintf(stderr, PROG ": %s: event %lld: map does not decode\n", path,
                (long long)ev->eventnum);
        return -1;
    }
    if (imoabc_lcm_map_check(&m, IMOABC_MAX_CELLS, &v) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: event %lld: bad map: %s\n", path, (long long)ev->eventnum,
                v.err.reason);
        imoabc_occupancy_map_t_decode_cleanup(&m);
        return -1;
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
    if (s->log_has_set && !o->last_set) {
        return 0;
    }
    if (imoabc_pareto_set_t_decode(data, 0, ev->datalen, &m) < 0) {
        fprintf(stderr, PROG ": %s: event %lld: Pareto set does not decode\n", path,
                (long long)ev->eventnum);
        return -1;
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
                fprintf(stderr, PROG ": %s: event %lld: path %d is malformed\n", path,
                        (long long)ev->eventnum, (int)i);
                imoabc_pareto_set_t_decode_cleanup(&m);
                return -1;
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
    if (imoabc_robot_state_t_decode(data, 0, ev->datalen, &m) < 0 ||
        imoabc_lcm_state_check(&m, &v) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: event %lld: bad robot state\n", path,
                (long long)ev->eventnum);
        return -1;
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
        s->cap_poses = cap;
    }
    s->poses[s->n_poses].x = m.x;
    s->poses[s->n_poses].y = m.y;
    s->poses[s->n_poses].theta_rad = m.theta;
    s->n_poses++;
    return 0;
}

/* The log through src/lcm/logread.h: every length checked against the
 * file before anything is allocated, one payload in memory at a time.
 * Damaged stretches are skipped and reported with their count; a payload
 * that frames but is not the message of its channel is an error. */
int read_log(const options_t *o, state_t *s)
{
    static imoabc_log_reader_t log;
    imoabc_log_event_t ev;
    const uint8_t *data;
    long k;
    int rc = 0, got = 0;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];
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
        if (imoabc_log_data(&log, &data, &err) != IMOABC_OK ||
            imoabc_wire_check(type, data, (size_t)ev.datalen, &err) != IMOABC_OK) {
            fprintf(stderr, PROG ": %s: event %lld on %s (byte %lld): %s\n", o->lcm_log,
                    (long long)ev.eventnum, ev.channel, (long long)ev.offset, err.reason);
            rc = -1;
        } else {
            rc = is_map ? log_map(s, &ev, data, o->lcm_log)
                        : is_state ? log_state(s, &ev, data, o->lcm_log)
                                   : log_pareto(s, o, &ev, data, o->lcm_log);
        }
    }
    if (rc == 0 && got < 0) {
        fprintf(stderr, PROG ": %s\n", imoabc_error_format(&err, msg, sizeof msg));
        rc = -1;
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
