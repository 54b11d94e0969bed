/* lcmtest.c - helpers of the LCM tests (see lcmtest.h). */
#include "lcmtest.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "lcm/convert.h"

int lt_grid_make(lt_grid_t *g, int variant)
{
    size_t n = imoabc_grid_size(50, 50);
    memset(g, 0, sizeof *g);
    g->buf = malloc(n);
    if (g->buf == NULL ||
        imoabc_grid_init(&g->grid, 50, 50, 10.0, 0.0, 0.0, g->buf, n) != IMOABC_OK) {
        return -1;
    }
    if (imoabc_grid_add_rect(&g->grid, 200.0, 100.0, 300.0, 400.0) != IMOABC_OK) {
        return -1;
    }
    if (variant == 1 && imoabc_grid_add_rect(&g->grid, 350.0, 200.0, 420.0, 300.0) != IMOABC_OK) {
        return -1;
    }
    imoabc_inflation_default(&g->inf);
    return imoabc_grid_finalize(&g->grid, &g->inf) == IMOABC_OK ? 0 : -1;
}

void lt_grid_free(lt_grid_t *g)
{
    free(g->buf);
    g->buf = NULL;
}

void *lt_encode_map(const lt_grid_t *g, int64_t map_id, int *len)
{
    imoabc_occupancy_map_t m;
    size_t n = (size_t)g->grid.width * (size_t)g->grid.height;
    int8_t *cells = malloc(n);
    float layers[IMOABC_MAX_INFLATION_LAYERS];
    void *buf = NULL;

    if (cells != NULL &&
        imoabc_lcm_map_from_grid(&g->grid, &g->inf, 1, map_id, "test", &m, cells, n, layers) ==
            IMOABC_OK) {
        *len = imoabc_occupancy_map_t_encoded_size(&m);
        buf = malloc((size_t)*len);
        if (buf != NULL && imoabc_occupancy_map_t_encode(buf, 0, *len, &m) != *len) {
            free(buf);
            buf = NULL;
        }
    }
    free(cells);
    return buf;
}

void *lt_encode_request(const imoabc_plan_request_t *r, int *len)
{
    void *buf;
    *len = imoabc_plan_request_t_encoded_size(r);
    buf = malloc((size_t)*len);
    if (buf != NULL) {
        imoabc_plan_request_t_encode(buf, 0, *len, r);
    }
    return buf;
}

void *lt_encode_state(const imoabc_robot_state_t *s, int *len)
{
    void *buf;
    *len = imoabc_robot_state_t_encoded_size(s);
    buf = malloc((size_t)*len);
    if (buf != NULL) {
        imoabc_robot_state_t_encode(buf, 0, *len, s);
    }
    return buf;
}

void *lt_encode_command(const imoabc_robot_command_t *c, int *len)
{
    void *buf;
    *len = imoabc_robot_command_t_encoded_size(c);
    buf = malloc((size_t)*len);
    if (buf != NULL) {
        imoabc_robot_command_t_encode(buf, 0, *len, c);
    }
    return buf;
}

void lt_command_default(imoabc_robot_command_t *c, int8_t kind, int64_t id, int64_t request)
{
    memset(c, 0, sizeof *c);
    c->utime = 1;
    c->command_id = id;
    c->command = kind;
    c->request_id = request;
}

void lt_request_default(imoabc_plan_request_t *r, int64_t id)
{
    memset(r, 0, sizeof *r);
    r->utime = 1;
    r->request_id = id;
    r->start_x = 20.0;
    r->start_y = 250.0;
    r->goal_x = 480.0;
    r->goal_y = 250.0;
    r->max_iterations = 20;
    r->seed = 7;
    r->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
}

static void on_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                   void *user)
{
    lt_collector_t *c = user;
    (void)rb;
    (void)ch;
    if (c->last_set != NULL) {
        imoabc_pareto_set_t_destroy(c->last_set);
    }
    c->last_set = imoabc_pareto_set_t_copy(m);
    c->pareto_count++;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch,
                      const imoabc_planner_status_t *m, void *user)
{
    lt_collector_t *c = user;
    (void)rb;
    (void)ch;
    c->status_count++;
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED && m->code >= 0 && m->code < 16) {
        c->rejected_by_code[m->code]++;
        snprintf(c->last_reject_reason, sizeof c->last_reject_reason, "%s",
                 m->reason != NULL ? m->reason : "");
        c->last_reject_request_id = m->request_id;
        c->last_reject_command_id = m->command_id;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_COMMAND) {
        c->commands++;
        c->last_command = *m;
        c->last_command.channel = NULL;
        c->last_command.reason = NULL;
        snprintf(c->last_command_reason, sizeof c->last_command_reason, "%s",
                 m->reason != NULL ? m->reason : "");
        c->wheels_at_command = c->wheels_count;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED) {
        c->goal_reached++;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_RECONNECTED) {
        c->reconnected++;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_PARAMS) {
        c->params_applied++;
        (void)snprintf(c->last_params_reason, sizeof c->last_params_reason, "%s",
                       m->reason != NULL ? m->reason : "");
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_MAP_ACCEPTED) {
        c->map_accepted++;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REPLAN) {
        c->replans++;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_HEARTBEAT &&
        m->state == IMOABC_PLANNER_STATUS_T_STATE_PLANNING) {
        c->planning_heartbeats++;
        if (m->iterations > c->planning_iterations_max) {
            c->planning_iterations_max = m->iterations;
        }
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE) {
        c->plan_done_distance = m->distance_to_goal;
    }
    c->last_status_fields = *m;
    c->last_status_fields.channel = NULL;
    c->last_status_fields.reason = NULL;
}

static void on_wheels(const lcm_recv_buf_t *rb, const char *ch, const imoabc_wheel_speeds_t *m,
                      void *user)
{
    lt_collector_t *c = user;
    (void)rb;
    (void)ch;
    if (c->wheels_count > 0) {
        double d1 = fabs(m->w1 - c->last_wheels.w1), d2 = fabs(m->w2 - c->last_wheels.w2);
        c->max_wheel_step = fmax(c->max_wheel_step, fmax(d1, d2));
    }
    c->wheels_count++;
    c->last_wheels = *m;
    if (c->wheel_hist_n < LT_WHEEL_HIST) {
        c->wheel_hist[c->wheel_hist_n++] = *m;
    }
}

void lt_collector_subscribe(lt_collector_t *c, lcm_t *lc)
{
    c->lc = lc;
    c->s_set = imoabc_pareto_set_t_subscribe(lc, "IMOABC_PARETO_SET", on_set, c);
    c->s_status = imoabc_planner_status_t_subscribe(lc, "IMOABC_PLANNER_STATUS", on_status, c);
    imoabc_planner_status_t_subscription_set_queue_capacity(c->s_status, 100000);
    c->s_wheels = imoabc_wheel_speeds_t_subscribe(lc, "IMOABC_WHEEL_SPEEDS", on_wheels, c);
}

void lt_collector_free(lt_collector_t *c)
{
    if (c->lc != NULL) {
        imoabc_pareto_set_t_unsubscribe(c->lc, c->s_set);
        imoabc_planner_status_t_unsubscribe(c->lc, c->s_status);
        imoabc_wheel_speeds_t_unsubscribe(c->lc, c->s_wheels);
        c->lc = NULL;
    }
    if (c->last_set != NULL) {
        imoabc_pareto_set_t_destroy(c->last_set);
        c->last_set = NULL;
    }
}

void lt_robot_init(lt_robot_t *r, double x, double y, double theta)
{
    memset(r, 0, sizeof *r);
    imoabc_robot_default(&r->robot);
    r->map_unit_m = 0.01;
    r->pose.x = x;
    r->pose.y = y;
    r->pose.theta_rad = theta;
}

void lt_robot_step(lt_robot_t *r, double dt_s)
{
    double v, w;
    if (imoabc_kinematics_forward(&r->robot, r->w1, r->w2, &v, &w) == IMOABC_OK) {
        (void)imoabc_kinematics_integrate(&r->pose, v / r->map_unit_m, w, dt_s, &r->pose);
    }
}

void lt_robot_state(const lt_robot_t *r, imoabc_robot_state_t *s)
{
    double v = 0.0, w = 0.0;
    (void)imoabc_kinematics_forward(&r->robot, r->w1, r->w2, &v, &w);
    memset(s, 0, sizeof *s);
    s->utime = lt_now_us();
    s->x = r->pose.x;
    s->y = r->pose.y;
    s->theta = r->pose.theta_rad;
    s->v = v / r->map_unit_m;
    s->w = w;
    s->w1 = r->w1;
    s->w2 = r->w2;
    s->collision = 0;
}

int64_t lt_now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

int lt_free_port(void)
{
    struct sockaddr_in a;
    socklen_t alen = sizeof a;
    int fd = socket(AF_INET, SOCK_STREAM, 0), port = -1;
    if (fd < 0) {
        return -1;
    }
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    if (bind(fd, (struct sockaddr *)&a, sizeof a) == 0 &&
        getsockname(fd, (struct sockaddr *)&a, &alen) == 0) {
        port = ntohs(a.sin_port);
    }
    close(fd);
    return port;
}

pid_t lt_spawn(char *const argv[], const char *log_path)
{
    pid_t pid = fork();
    if (pid == 0) {
        if (log_path != NULL) {
            int fd = open(log_path, O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd >= 0) {
                dup2(fd, 1);
                dup2(fd, 2);
                close(fd);
            }
        }
        execvp(argv[0], argv);
        _exit(127);
    }
    return pid;
}

void lt_stop(pid_t pid)
{
    int i, status;
    if (pid <= 0) {
        return;
    }
    kill(pid, SIGTERM);
    for (i = 0; i < 300; i++) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return;
        }
        lt_sleep_ms(10);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
}

int lt_wait_port(int port, int timeout_ms)
{
    int64_t end = lt_now_us() + (int64_t)timeout_ms * 1000;
    while (lt_now_us() < end) {
        struct sockaddr_in a;
        int fd = socket(AF_INET, SOCK_STREAM, 0), ok;
        memset(&a, 0, sizeof a);
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons((uint16_t)port);
        ok = fd >= 0 && connect(fd, (struct sockaddr *)&a, sizeof a) == 0;
        if (fd >= 0) {
            close(fd);
        }
        if (ok) {
            return 0;
        }
        lt_sleep_ms(50);
    }
    return -1;
}

void lt_sleep_ms(int ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (long)(ms % 1000) * 1000000L;
    while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
    }
}

long lt_rss_kb(pid_t pid)
{
    char path[64], line[256];
    long kb = -1;
    FILE *f;
    snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
    f = fopen(path, "r");
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "VmRSS:", 6) == 0) {
            kb = strtol(line + 6, NULL, 10);
            break;
        }
    }
    fclose(f);
    return kb;
}

int lt_have_java(const char *jar)
{
    const char *path = getenv("PATH"), *p;
    char buf[4096];

    if (jar == NULL || access(jar, R_OK) != 0) {
        return 0;
    }
    for (p = path; p != NULL && *p != '\0';) {
        const char *colon = strchr(p, ':');
        size_t n = colon != NULL ? (size_t)(colon - p) : strlen(p);
        snprintf(buf, sizeof buf, "%.*s/java", (int)n, p);
        if (access(buf, X_OK) == 0) {
            return 1;
        }
        p = colon != NULL ? colon + 1 : NULL;
    }
    return 0;
}

pid_t lt_start_hub(const char *jar, int port, const char *log_path)
{
    char p[16];
    char *argv[] = {(char *)"java", (char *)"-cp", (char *)jar, (char *)"lcm.lcm.TCPService", p,
                    NULL};
    pid_t pid;

    snprintf(p, sizeof p, "%d", port);
    pid = lt_spawn(argv, log_path);
    if (pid > 0 && lt_wait_port(port, 20000) != 0) {
        lt_stop(pid);
        pid = -1;
    }
    return pid;
}
