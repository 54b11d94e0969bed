/*
 * gridseed.c - IMO-ABC's grid seeds (see imoabc/gridseed.h): BOA* under
 * bounds of its own, then a spread of its front into the population.
 */
#include "imoabc/gridseed.h"

#include "core/planners/abc_internal.h"

imoabc_status_t imoabc_grid_seeds_boa_config(const imoabc_abc_config_t *cfg,
                                             imoabc_boa_config_t *boa)
{
    if (cfg == NULL || boa == NULL) {
        return IMOABC_ERR_INVAL;
    }
    imoabc_boa_config_default(boa);
    boa->max_nodes = cfg->grid_seed_labels;
    boa->max_open = cfg->grid_seed_labels;
    boa->max_solutions = cfg->grid_seed_solutions;
    /* Steps of a quarter of BOA*'s own: with a robot margin of half a cell
     * or more every move is a segment test, and a deadline's driver judges
     * the next step by the last. */
    boa->expansions_per_step = 1024;
    return IMOABC_OK;
}

int32_t imoabc_grid_seeds_used(const imoabc_abc_config_t *cfg, int32_t width, int32_t height)
{
    if (cfg == NULL || cfg->paper || (cfg->improve & IMOABC_IMPROVE_GRID_SEEDS) == 0u ||
        cfg->grid_seeds < 1 || width < 1 || height < 1) {
        return 0;
    }
    return (int64_t)width * (int64_t)height <= (int64_t)cfg->grid_seed_max_cells;
}

size_t imoabc_grid_seeds_size(const imoabc_abc_config_t *cfg, int32_t width, int32_t height)
{
    imoabc_boa_config_t boa;

    if (imoabc_abc_config_check(cfg) != IMOABC_OK || !imoabc_grid_seeds_used(cfg, width, height)) {
        return 0;
    }
    (void)imoabc_grid_seeds_boa_config(cfg, &boa);
    return imoabc_boa_size(&boa, width, height);
}

imoabc_status_t imoabc_grid_seeds_init(imoabc_grid_seeds_t *g, const imoabc_abc_config_t *cfg,
                                       const imoabc_grid_t *grid, imoabc_point_t start,
                                       imoabc_point_t goal, void *buf, size_t len)
{
    imoabc_boa_config_t boa;
    imoabc_status_t st;

    if (g == NULL || cfg == NULL || grid == NULL) {
        return IMOABC_ERR_INVAL;
    }
    g->state = IMOABC_GRID_SEEDS_OFF;
    g->want = cfg->grid_seeds;
    g->taken = g->accepted = g->steps = g->cut = g->safest = 0;
    g->ended = IMOABC_OK;
    g->bytes = imoabc_grid_seeds_size(cfg, grid->width, grid->height);
    if (g->bytes == 0) {
        return IMOABC_OK;
    }
    if (len < g->bytes) {
        return IMOABC_ERR_NOMEM;
    }
    (void)imoabc_grid_seeds_boa_config(cfg, &boa);
    st = imoabc_boa_init(&g->boa, &boa, grid, start, goal, buf, len);
    if (st != IMOABC_OK) {
        g->ended = st; /* the task as BOA* sees it: IMO-ABC plans it unseeded */
        return st == IMOABC_ERR_NOMEM ? st : IMOABC_OK;
    }
    g->state = IMOABC_GRID_SEEDS_RUNNING;
    return IMOABC_OK;
}

/* g->seed into the population, counted as offered and, if it is kept, as
 * kept. */
static imoabc_status_t seed_one(imoabc_grid_seeds_t *g, imoabc_abc_t *pl)
{
    int32_t acc = 0;
    imoabc_status_t st = imoabc_abc_seed(pl, &g->seed, 1, &acc);

    g->taken += 1;
    g->accepted += acc;
    return st;
}

/* BOA* has ended with solutions 0 .. n-1 in order of length: offer k of
 * them, spread evenly from the shortest (0) to the safest (n - 1), one at a
 * time through the stage's own path. A solution with more turns than a
 * path may hold is skipped, as is one the current grid refuses. */
static imoabc_status_t offer_seeds(imoabc_grid_seeds_t *g, imoabc_abc_t *pl, int32_t n)
{
    int32_t room = pl->cfg.population - pl->filled;
    int32_t k = g->want < n ? g->want : n, i;

    k = k < room ? k : room;
    for (i = 0; i < k; ++i) {
        int32_t at = k == 1 ? 0 : (int32_t)(((int64_t)i * (n - 1) + (k - 1) / 2) / (k - 1));
        imoabc_status_t st;
        if (imoabc_boa_solution_path(&g->boa, at, &g->seed) != IMOABC_OK) {
            continue;
        }
        st = seed_one(g, pl);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    return IMOABC_OK;
}

/* BOA* stopped before its front was complete (a bound, or cut short): what
 * it found is the short end. The cost heuristic's backward Dijkstra, when
 * complete, already holds the other end: the safest cell path. */
static imoabc_status_t offer_safest(imoabc_grid_seeds_t *g, imoabc_abc_t *pl)
{
    if (pl->filled >= pl->cfg.population ||
        imoabc_boa_safest_path(&g->boa, &g->seed, NULL) != IMOABC_OK) {
        return IMOABC_OK;
    }
    g->safest = 1;
    return seed_one(g, pl);
}

/* IMO-ABC can still take seeds: it is initialising, has room, and has not
 * failed, or failed only to find a path the seeds may give it. */
static int32_t has_room(const imoabc_grid_seeds_t *g, const imoabc_abc_t *pl)
{
    return pl->progress.phase == IMOABC_PHASE_INIT && pl->filled < pl->cfg.population &&
           (pl->progress.failed == IMOABC_OK || imoabc_grid_seeds_can_rescue(g, pl));
}

/* BOA* has ended (ended its last status, OK when cut short): seed from it. */
static imoabc_status_t seed_from_boa(imoabc_grid_seeds_t *g, imoabc_abc_t *pl,
                                     imoabc_status_t ended)
{
    imoabc_boa_stats_t stats;
    imoabc_status_t st = IMOABC_OK;

    if (imoabc_boa_stats(&g->boa, &stats) == IMOABC_OK && stats.solutions > 0) {
        st = offer_seeds(g, pl, stats.solutions);
    }
    if (st == IMOABC_OK && ended != IMOABC_ERR_DONE) {
        st = offer_safest(g, pl);
    }
    return st;
}

int32_t imoabc_grid_seeds_step(imoabc_grid_seeds_t *g, imoabc_abc_t *pl, imoabc_status_t *st)
{
    imoabc_status_t bs;

    if (g == NULL || pl == NULL || st == NULL || g->state != IMOABC_GRID_SEEDS_RUNNING ||
        pl->grid == NULL || !pl->stepped) {
        return 0;
    }
    if (!has_room(g, pl)) {
        g->state = IMOABC_GRID_SEEDS_DONE; /* no room left: the caller's seeds filled it */
        return 0;
    }
    g->steps += 1;
    *st = IMOABC_OK;
    bs = imoabc_boa_step(&g->boa);
    if (bs == IMOABC_OK) {
        return 1;
    }
    g->state = IMOABC_GRID_SEEDS_DONE;
    g->ended = bs;
    *st = seed_from_boa(g, pl, bs);
    if (*st == IMOABC_OK && pl->progress.failed != IMOABC_OK) {
        *st = pl->progress.failed; /* nothing rescued the run: its own failure stands */
    }
    return 1;
}

imoabc_status_t imoabc_grid_seeds_cut(imoabc_grid_seeds_t *g, imoabc_abc_t *pl,
                                      imoabc_grid_seeds_cut_t why)
{
    int32_t room;

    if (g == NULL || pl == NULL ||
        (why != IMOABC_GRID_SEEDS_CUT_SHARE && why != IMOABC_GRID_SEEDS_CUT_STOP)) {
        return IMOABC_ERR_INVAL;
    }
    if (g->state != IMOABC_GRID_SEEDS_RUNNING || pl->grid == NULL || !pl->stepped) {
        return IMOABC_OK; /* not begun, or already over: nothing to cut */
    }
    if (why == IMOABC_GRID_SEEDS_CUT_SHARE && imoabc_grid_seeds_can_rescue(g, pl)) {
        return IMOABC_OK; /* the sampling found no path and only BOA* still can */
    }
    room = has_room(g, pl);
    g->state = IMOABC_GRID_SEEDS_DONE;
    g->cut = (int32_t)why;
    return room ? seed_from_boa(g, pl, IMOABC_OK) : IMOABC_OK; /* the short end found so far */
}

int32_t imoabc_grid_seeds_can_rescue(const imoabc_grid_seeds_t *g, const imoabc_abc_t *pl)
{
    return g != NULL && pl != NULL && g->state == IMOABC_GRID_SEEDS_RUNNING && pl->grid != NULL &&
           pl->progress.phase == IMOABC_PHASE_INIT && pl->filled == 0 &&
           pl->progress.failed == IMOABC_ERR_NO_PATH;
}

imoabc_status_t imoabc_grid_seeds_report(const imoabc_grid_seeds_t *g,
                                         imoabc_grid_seeds_info_t *info)
{
    imoabc_boa_stats_t stats;

    if (g == NULL || info == NULL) {
        return IMOABC_ERR_INVAL;
    }
    info->state = g->state;
    info->taken = g->taken;
    info->accepted = g->accepted;
    info->steps = g->steps;
    info->ended = g->ended;
    info->bytes = g->bytes;
    info->cut = g->cut;
    info->safest = g->safest;
    info->front = 0;
    info->expansions = 0;
    if (g->state != IMOABC_GRID_SEEDS_OFF && imoabc_boa_stats(&g->boa, &stats) == IMOABC_OK) {
        info->front = stats.solutions;
        info->expansions = stats.expansions;
    }
    return IMOABC_OK;
}
