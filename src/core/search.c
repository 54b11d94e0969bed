/*
 * search.c - one interface over the four searches (see imoabc/search.h).
 *
 * The dispatch is one switch on the tag per operation, in this file: the
 * core's rules (tools/check-core-rules.sh) refuse calls through function
 * pointers, so that every call the core makes is visible in its call graph.
 */
#include "imoabc/search.h"

#include <stdint.h>

const char *imoabc_algo_name(imoabc_algo_t algo)
{
    switch (algo) {
    case IMOABC_ALGO_ABC: return "IMO-ABC";
    case IMOABC_ALGO_NSGA2: return "NSGA-II";
    case IMOABC_ALGO_MOPSO: return "MO-PSO";
    case IMOABC_ALGO_BOA: return "BOA*";
    }
    return "?";
}

imoabc_status_t imoabc_search_config_default(imoabc_search_config_t *cfg, imoabc_algo_t algo)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    cfg->algo = algo;
    switch (algo) {
    case IMOABC_ALGO_ABC: imoabc_abc_config_default(&cfg->u.abc); return IMOABC_OK;
    case IMOABC_ALGO_NSGA2: imoabc_nsga2_config_default(&cfg->u.nsga2); return IMOABC_OK;
    case IMOABC_ALGO_MOPSO: imoabc_mopso_config_default(&cfg->u.mopso); return IMOABC_OK;
    case IMOABC_ALGO_BOA: imoabc_boa_config_default(&cfg->u.boa); return IMOABC_OK;
    }
    return IMOABC_ERR_INVAL;
}

size_t imoabc_search_size(const imoabc_search_config_t *cfg, int32_t width, int32_t height)
{
    if (cfg == NULL || imoabc_grid_size(width, height) == 0) {
        return 0;
    }
    switch (cfg->algo) {
    case IMOABC_ALGO_ABC: {
        size_t a = imoabc_abc_size(&cfg->u.abc);
        size_t g = imoabc_grid_seeds_size(&cfg->u.abc, width, height);
        return a == 0 || g > SIZE_MAX - a ? 0 : a + g;
    }
    case IMOABC_ALGO_NSGA2: return imoabc_nsga2_size(&cfg->u.nsga2);
    case IMOABC_ALGO_MOPSO: return imoabc_mopso_size(&cfg->u.mopso);
    case IMOABC_ALGO_BOA: return imoabc_boa_size(&cfg->u.boa, width, height);
    }
    return 0;
}

/* IMO-ABC in the first imoabc_abc_size bytes, its grid seeds' BOA* after. */
static imoabc_status_t init_abc(imoabc_search_t *s, const imoabc_abc_config_t *cfg,
                                const imoabc_grid_t *grid, imoabc_point_t start,
                                imoabc_point_t goal, void *buf, size_t len)
{
    size_t own = imoabc_abc_size(cfg);
    imoabc_status_t st;

    st = imoabc_abc_init(&s->u.abc, cfg, grid, start, goal, buf, own > 0 && own < len ? own : len);
    if (st == IMOABC_OK && grid != NULL) {
        /* own < len here whenever the seeds need bytes (len >= own + theirs). */
        st = imoabc_grid_seeds_init(&s->seeds, cfg, grid, start, goal,
                                    own < len ? (unsigned char *)buf + own : NULL,
                                    own < len ? len - own : 0);
        if (st != IMOABC_OK) {
            s->u.abc.grid = NULL; /* no run: as a failed init of IMO-ABC itself */
        }
    }
    return st;
}

imoabc_status_t imoabc_search_init(imoabc_search_t *s, const imoabc_search_config_t *cfg,
                                   const imoabc_grid_t *grid, imoabc_point_t start,
                                   imoabc_point_t goal, void *buf, size_t len)
{
    if (s == NULL || cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    s->algo = cfg->algo;
    s->seeds.state = IMOABC_GRID_SEEDS_OFF;
    s->seeds.bytes = 0;
    switch (cfg->algo) {
    case IMOABC_ALGO_ABC:
        return init_abc(s, &cfg->u.abc, grid, start, goal, buf, len);
    case IMOABC_ALGO_NSGA2:
        return imoabc_nsga2_init(&s->u.nsga2, &cfg->u.nsga2, grid, start, goal, buf, len);
    case IMOABC_ALGO_MOPSO:
        return imoabc_mopso_init(&s->u.mopso, &cfg->u.mopso, grid, start, goal, buf, len);
    case IMOABC_ALGO_BOA:
        return imoabc_boa_init(&s->u.boa, &cfg->u.boa, grid, start, goal, buf, len);
    }
    return IMOABC_ERR_INVAL;
}

imoabc_status_t imoabc_search_step(imoabc_search_t *s)
{
    if (s == NULL) {
        return IMOABC_ERR_INVAL;
    }
    switch (s->algo) {
    case IMOABC_ALGO_ABC: {
        imoabc_status_t st;
        if (imoabc_grid_seeds_step(&s->seeds, &s->u.abc, &st)) {
            return st;
        }
        st = imoabc_abc_step(&s->u.abc);
        /* The sampling found no path: the grid seeds may. */
        return st == IMOABC_ERR_NO_PATH && imoabc_grid_seeds_can_rescue(&s->seeds, &s->u.abc)
                   ? IMOABC_OK
                   : st;
    }
    case IMOABC_ALGO_NSGA2: return imoabc_nsga2_step(&s->u.nsga2);
    case IMOABC_ALGO_MOPSO: return imoabc_mopso_step(&s->u.mopso);
    case IMOABC_ALGO_BOA: return imoabc_boa_step(&s->u.boa);
    }
    return IMOABC_ERR_INVAL;
}

imoabc_status_t imoabc_search_result(imoabc_search_t *s, imoabc_result_t *res)
{
    if (s == NULL) {
        return IMOABC_ERR_INVAL;
    }
    switch (s->algo) {
    case IMOABC_ALGO_ABC: return imoabc_abc_result(&s->u.abc, res);
    case IMOABC_ALGO_NSGA2: return imoabc_nsga2_result(&s->u.nsga2, res);
    case IMOABC_ALGO_MOPSO: return imoabc_mopso_result(&s->u.mopso, res);
    case IMOABC_ALGO_BOA: return imoabc_boa_result(&s->u.boa, res);
    }
    return IMOABC_ERR_INVAL;
}

imoabc_status_t imoabc_search_progress(const imoabc_search_t *s, imoabc_progress_t *p)
{
    if (s == NULL) {
        return IMOABC_ERR_INVAL;
    }
    switch (s->algo) {
    case IMOABC_ALGO_ABC: return imoabc_abc_progress(&s->u.abc, p);
    case IMOABC_ALGO_NSGA2: return imoabc_nsga2_progress(&s->u.nsga2, p);
    case IMOABC_ALGO_MOPSO: return imoabc_mopso_progress(&s->u.mopso, p);
    case IMOABC_ALGO_BOA: return imoabc_boa_progress(&s->u.boa, p);
    }
    return IMOABC_ERR_INVAL;
}

imoabc_status_t imoabc_search_grid_seeds(const imoabc_search_t *s,
                                         imoabc_grid_seeds_info_t *info)
{
    imoabc_progress_t p;
    imoabc_status_t st;

    if (s == NULL || info == NULL) {
        return IMOABC_ERR_INVAL;
    }
    st = imoabc_search_progress(s, &p);
    if (st != IMOABC_OK) {
        return st;
    }
    return imoabc_grid_seeds_report(&s->seeds, info);
}

imoabc_status_t imoabc_search_grid_seeds_cut(imoabc_search_t *s, imoabc_grid_seeds_cut_t why)
{
    imoabc_progress_t p;
    imoabc_status_t st;

    if (s == NULL) {
        return IMOABC_ERR_INVAL;
    }
    st = imoabc_search_progress(s, &p);
    if (st != IMOABC_OK) {
        return st;
    }
    return s->algo == IMOABC_ALGO_ABC ? imoabc_grid_seeds_cut(&s->seeds, &s->u.abc, why)
                                      : IMOABC_OK;
}
