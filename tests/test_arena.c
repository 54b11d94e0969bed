/*
 * test_arena.c - the one carver of caller buffers (src/core/arena.c), and
 * that every module's _size is exactly what its _init carves.
 *
 * The arena starts its first take at the buffer's first 16-byte boundary
 * and always keeps room for the worst lead-in to it: 15 bytes, for a
 * buffer that starts one byte past a boundary. So, for the grid and for
 * each of the four planners, on maps of 8 x 8, 50 x 30 and 200 x 200
 * cells and several configurations:
 *   - a buffer of exactly _size bytes works at every alignment 0..15;
 *   - at the worst one (base + 1 of a 16-aligned block) the last array
 *     carved ends on the buffer's last byte, and every array lies inside;
 *   - one byte less is NOMEM, at the worst alignment and at the best.
 * The last array carved is the front's segment cache for IMO-ABC, NSGA-II
 * and MO-PSO (the front is carved after the planner's own arrays), the
 * result's scratch objectives for BOA* and the neighbour masks for the grid.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "imoabc/boa.h"
#include "imoabc/grid.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/abc.h"

#define WORST 1u /* offset from a 16-byte boundary with the longest lead-in */
#define ALIGNMENTS 16u

/* A 16-aligned block with room for len bytes at any offset 0..15. */
static unsigned char *block(size_t len)
{
    void *p = NULL;
    assert_int_equal(posix_memalign(&p, 16, len + ALIGNMENTS), 0);
    memset(p, 0, len + ALIGNMENTS);
    return p;
}

/* ---- the arena itself ------------------------------------------------------ */

static void test_take_aligns_and_counts(void **state)
{
    unsigned char *buf = block(64);
    imoabc_arena_t a;
    unsigned char *p, *q;
    (void)state;

    /* Sizing: 15 bytes of lead-in, 3 bytes, then 8 at a multiple of 8. */
    imoabc_arena_init(&a, NULL, 0);
    assert_null(imoabc_arena_take(&a, 3, 1, 1));
    assert_null(imoabc_arena_take(&a, 1, 8, 8));
    assert_false(imoabc_arena_failed(&a));
    assert_int_equal(imoabc_arena_used(&a), 15 + 8 + 8);
    /* The same takes over buf + 1: the first boundary is buf + 16. */
    imoabc_arena_init(&a, buf + 1, 31);
    p = imoabc_arena_take(&a, 3, 1, 1);
    q = imoabc_arena_take(&a, 1, 8, 8);
    assert_ptr_equal(p, buf + 16);
    assert_ptr_equal(q, buf + 24);
    assert_int_equal(imoabc_arena_used(&a), 31);
    /* Aligned, the takes start at once, but the room is the same. */
    imoabc_arena_init(&a, buf, 30);
    assert_ptr_equal(imoabc_arena_take(&a, 3, 1, 1), buf);
    assert_null(imoabc_arena_take(&a, 1, 8, 8));
    assert_true(imoabc_arena_failed(&a));
    assert_int_equal(imoabc_arena_used(&a), 0);
    free(buf);
}

static void test_take_refuses_before_forming_a_pointer(void **state)
{
    enum { LEN = 64 };
    unsigned char *buf = block(LEN);
    imoabc_arena_t a;
    (void)state;

    /* count * elem_size overflows. */
    imoabc_arena_init(&a, buf, LEN);
    assert_null(imoabc_arena_take(&a, SIZE_MAX / 2u + 1u, 2, 1));
    assert_true(imoabc_arena_failed(&a));
    /* Far beyond the buffer, and in a sizing pass beyond SIZE_MAX. */
    imoabc_arena_init(&a, buf, LEN);
    assert_null(imoabc_arena_take(&a, SIZE_MAX - 8u, 1, 1));
    assert_true(imoabc_arena_failed(&a));
    imoabc_arena_init(&a, NULL, 0);
    assert_null(imoabc_arena_take(&a, SIZE_MAX - 10u, 1, 1));
    assert_true(imoabc_arena_failed(&a));
    /* A failure sticks: a later small take is refused too. */
    assert_null(imoabc_arena_take(&a, 1, 1, 1));
    assert_int_equal(imoabc_arena_used(&a), 0);
    /* Malformed alignments. */
    imoabc_arena_init(&a, buf, LEN);
    assert_null(imoabc_arena_take(&a, 1, 1, 3));
    assert_true(imoabc_arena_failed(&a));
    imoabc_arena_init(&a, buf, LEN);
    assert_null(imoabc_arena_take(&a, 1, 1, 32));
    assert_true(imoabc_arena_failed(&a));
    /* Less than the worst lead-in: nothing fits, not even 0 bytes. */
    imoabc_arena_init(&a, buf, 14);
    assert_true(imoabc_arena_failed(&a));
    /* Exactly full, then one byte more. */
    imoabc_arena_init(&a, buf + 1, 15 + 16);
    assert_non_null(imoabc_arena_take(&a, 16, 1, 16));
    assert_non_null(imoabc_arena_take(&a, 0, 8, 8));
    assert_null(imoabc_arena_take(&a, 1, 1, 1));
    free(buf);
}

/* ---- the modules ------------------------------------------------------------ */

typedef struct {
    int32_t w, h;
} dims_t;

static const dims_t dims[] = {{8, 8}, {50, 30}, {200, 200}};
#define NDIMS ((int32_t)(sizeof dims / sizeof dims[0]))

/* An empty, finalized w x h grid of unit cells in its own block. */
static unsigned char *empty_grid(imoabc_grid_t *g, int32_t w, int32_t h)
{
    size_t n = imoabc_grid_size(w, h);
    unsigned char *b = block(n);
    imoabc_inflation_t inf;

    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_init(g, w, h, 1.0, 0.0, 0.0, b, n), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(g, &inf), IMOABC_OK);
    return b;
}

static imoabc_point_t at(double x, double y)
{
    imoabc_point_t p;
    p.x = x;
    p.y = y;
    return p;
}

/* p (n bytes) lies in [lo, hi). */
static void inside(const unsigned char *lo, const unsigned char *hi, const void *p, size_t n)
{
    const unsigned char *c = p;
    assert_true(c >= lo && c + n <= hi);
    assert_true(((uintptr_t)c & 15u) == 0u);
}

/* One module's contract: init carves into the worst-aligned buffer of size
 * bytes up to its last byte (end_of reports the end of the last array and
 * checks the others), works at every alignment, and one byte less is
 * NOMEM. init_at returns the status for a buffer at b of len bytes. */
typedef imoabc_status_t (*init_fn)(void *ctx, unsigned char *b, size_t len);
typedef const unsigned char *(*end_fn)(void *ctx, const unsigned char *lo, size_t len);

static void contract(void *ctx, size_t size, init_fn init, end_fn end_of)
{
    unsigned char *blk;
    uint32_t off;

    assert_true(size > 0);
    blk = block(size);
    for (off = 0; off < ALIGNMENTS; ++off) {
        const unsigned char *end;
        assert_int_equal(init(ctx, blk + off, size), IMOABC_OK);
        end = end_of(ctx, blk + off, size);
        if (off == WORST) {
            assert_ptr_equal(end, blk + off + size);
        } else {
            assert_true(end <= blk + off + size);
        }
    }
    assert_int_equal(init(ctx, blk + WORST, size - 1), IMOABC_ERR_NOMEM);
    assert_int_equal(init(ctx, blk, size - 1), IMOABC_ERR_NOMEM);
    free(blk);
}

/* -- grid -- */

typedef struct {
    imoabc_grid_t g;
    int32_t w, h;
} grid_ctx_t;

static imoabc_status_t grid_init(void *ctx, unsigned char *b, size_t len)
{
    grid_ctx_t *c = ctx;
    return imoabc_grid_init(&c->g, c->w, c->h, 1.0, 0.0, 0.0, b, len);
}

static const unsigned char *grid_end(void *ctx, const unsigned char *lo, size_t len)
{
    const imoabc_grid_t *g = &((grid_ctx_t *)ctx)->g;
    size_t n = (size_t)g->width * (size_t)g->height;
    const unsigned char *end = (const unsigned char *)(g->near + n);

    inside(lo, lo + len, g->occupancy, n * sizeof(float));
    inside(lo, lo + len, g->cost, n * sizeof(float));
    inside(lo, lo + len, g->clearance, n * sizeof(float));
    inside(lo, lo + len, g->lines, sizeof(double));
    inside(lo, lo + len, g->component, n * sizeof(int32_t));
    inside(lo, lo + len, g->blocked, n);
    inside(lo, lo + len, g->near, n * sizeof(uint16_t));
    return end;
}

static void test_grid_size_is_what_init_carves(void **state)
{
    static grid_ctx_t c;
    int32_t d;
    (void)state;

    for (d = 0; d < NDIMS; ++d) {
        c.w = dims[d].w;
        c.h = dims[d].h;
        contract(&c, imoabc_grid_size(c.w, c.h), grid_init, grid_end);
    }
}

/* -- the front, common to the three population planners -- */

static const unsigned char *front_end(const imoabc_front_t *f, const unsigned char *lo,
                                      size_t len, int32_t cap, int32_t iters)
{
    size_t c1 = (size_t)cap + 1u;

    inside(lo, lo + len, f->archive.slots, c1 * sizeof(imoabc_path_t));
    inside(lo, lo + len, f->archive.crowd, c1 * sizeof(double));
    inside(lo, lo + len, f->archive.order, c1 * sizeof(int32_t));
    inside(lo, lo + len, f->sorted, c1 * sizeof(imoabc_path_t));
    inside(lo, lo + len, f->objs, c1 * sizeof(imoabc_objectives_t));
    inside(lo, lo + len, f->objs_scratch, c1 * sizeof(imoabc_objectives_t));
    inside(lo, lo + len, f->hv_history, ((size_t)iters + 1u) * sizeof(double));
    inside(lo, lo + len, f->cache.entries, IMOABC_SEG_CACHE_ENTRIES * sizeof(imoabc_seg_entry_t));
    return (const unsigned char *)(f->cache.entries + IMOABC_SEG_CACHE_ENTRIES);
}

/* -- IMO-ABC -- */

typedef struct {
    imoabc_abc_t pl;
    imoabc_abc_config_t cfg;
    const imoabc_grid_t *g;
} abc_ctx_t;

static imoabc_status_t abc_init(void *ctx, unsigned char *b, size_t len)
{
    abc_ctx_t *c = ctx;
    return imoabc_abc_init(&c->pl, &c->cfg, c->g, at(0.5, 0.5),
                           at(c->g->width - 0.5, c->g->height - 0.5), b, len);
}

static const unsigned char *abc_end(void *ctx, const unsigned char *lo, size_t len)
{
    const abc_ctx_t *c = ctx;
    inside(lo, lo + len, c->pl.pop, (size_t)c->cfg.population * sizeof(imoabc_abc_source_t));
    inside(lo, lo + len, c->pl.work, sizeof(imoabc_path_t));
    inside(lo, lo + len, c->pl.sums, sizeof(imoabc_seg_summary_t));
    inside(lo, lo + len, c->pl.nodes, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_rrt_node_t));
    inside(lo, lo + len, c->pl.chain, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_point_t));
    inside(lo, lo + len, c->pl.bins, sizeof(int32_t));
    return front_end(&c->pl.front, lo, len, c->cfg.archive_capacity, c->cfg.max_iterations);
}

/* Three configurations each: the defaults, a small one and a large one. */
static void vary(int32_t k, int32_t *pop, int32_t *cap, int32_t *iters, int32_t *nodes)
{
    static const int32_t p[3] = {0, 4, 256}, a[3] = {0, 2, 256}, i[3] = {0, 1, 3000},
                         n[3] = {0, 2, 8192};
    if (k > 0) {
        *pop = p[k];
        *cap = a[k];
        *iters = i[k];
        *nodes = n[k];
    }
}

static void test_abc_size_is_what_init_carves(void **state)
{
    static abc_ctx_t c;
    int32_t d, k;
    (void)state;

    for (d = 0; d < NDIMS; ++d) {
        imoabc_grid_t g;
        unsigned char *gb = empty_grid(&g, dims[d].w, dims[d].h);
        for (k = 0; k < 6; ++k) {
            imoabc_abc_config_default(&c.cfg);
            vary(k % 3, &c.cfg.population, &c.cfg.archive_capacity, &c.cfg.max_iterations,
                 &c.cfg.rrt_max_nodes);
            /* The improvements (the default) take no memory of their own:
             * the paper's algorithm carves the same. */
            c.cfg.paper = k >= 3;
            c.g = &g;
            contract(&c, imoabc_abc_size(&c.cfg), abc_init, abc_end);
        }
        free(gb);
    }
}

/* -- NSGA-II -- */

typedef struct {
    imoabc_nsga2_t ga;
    imoabc_nsga2_config_t cfg;
    const imoabc_grid_t *g;
} nsga2_ctx_t;

static imoabc_status_t nsga2_init(void *ctx, unsigned char *b, size_t len)
{
    nsga2_ctx_t *c = ctx;
    return imoabc_nsga2_init(&c->ga, &c->cfg, c->g, at(0.5, 0.5),
                             at(c->g->width - 0.5, c->g->height - 0.5), b, len);
}

static const unsigned char *nsga2_end(void *ctx, const unsigned char *lo, size_t len)
{
    const nsga2_ctx_t *c = ctx;
    size_t n2 = 2u * (size_t)c->cfg.population;
    inside(lo, lo + len, c->ga.pool, n2 * sizeof(imoabc_path_t));
    inside(lo, lo + len, c->ga.parent, (size_t)c->cfg.population * sizeof(int32_t));
    inside(lo, lo + len, c->ga.rank, n2 * sizeof(int32_t));
    inside(lo, lo + len, c->ga.crowd, n2 * sizeof(double));
    inside(lo, lo + len, c->ga.idx, n2 * sizeof(int32_t));
    inside(lo, lo + len, c->ga.idx2, n2 * sizeof(int32_t));
    inside(lo, lo + len, c->ga.members, n2 * sizeof(int32_t));
    inside(lo, lo + len, c->ga.nodes, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_rrt_node_t));
    inside(lo, lo + len, c->ga.chain, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_point_t));
    inside(lo, lo + len, c->ga.bins, sizeof(int32_t));
    return front_end(&c->ga.front, lo, len, c->cfg.archive_capacity, c->cfg.max_iterations);
}

static void test_nsga2_size_is_what_init_carves(void **state)
{
    static nsga2_ctx_t c;
    int32_t d, k;
    (void)state;

    for (d = 0; d < NDIMS; ++d) {
        imoabc_grid_t g;
        unsigned char *gb = empty_grid(&g, dims[d].w, dims[d].h);
        for (k = 0; k < 3; ++k) {
            imoabc_nsga2_config_default(&c.cfg);
            vary(k, &c.cfg.population, &c.cfg.archive_capacity, &c.cfg.max_iterations,
                 &c.cfg.rrt_max_nodes);
            c.g = &g;
            contract(&c, imoabc_nsga2_size(&c.cfg), nsga2_init, nsga2_end);
        }
        free(gb);
    }
}

/* -- MO-PSO -- */

typedef struct {
    imoabc_mopso_t ps;
    imoabc_mopso_config_t cfg;
    const imoabc_grid_t *g;
} mopso_ctx_t;

static imoabc_status_t mopso_init(void *ctx, unsigned char *b, size_t len)
{
    mopso_ctx_t *c = ctx;
    return imoabc_mopso_init(&c->ps, &c->cfg, c->g, at(0.5, 0.5),
                             at(c->g->width - 0.5, c->g->height - 0.5), b, len);
}

static const unsigned char *mopso_end(void *ctx, const unsigned char *lo, size_t len)
{
    const mopso_ctx_t *c = ctx;
    size_t np = (size_t)c->cfg.population;
    inside(lo, lo + len, c->ps.x, np * IMOABC_MAX_SEG_LINES * sizeof(double));
    inside(lo, lo + len, c->ps.v, np * IMOABC_MAX_SEG_LINES * sizeof(double));
    inside(lo, lo + len, c->ps.pb, np * IMOABC_MAX_SEG_LINES * sizeof(double));
    inside(lo, lo + len, c->ps.pb_viol, np * sizeof(double));
    inside(lo, lo + len, c->ps.viol, np * sizeof(double));
    inside(lo, lo + len, c->ps.pb_obj, np * sizeof(imoabc_objectives_t));
    inside(lo, lo + len, c->ps.obj, np * sizeof(imoabc_objectives_t));
    inside(lo, lo + len, c->ps.work, sizeof(imoabc_path_t));
    inside(lo, lo + len, c->ps.nodes, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_rrt_node_t));
    inside(lo, lo + len, c->ps.chain, (size_t)c->cfg.rrt_max_nodes * sizeof(imoabc_point_t));
    inside(lo, lo + len, c->ps.bins, sizeof(int32_t));
    inside(lo, lo + len, c->ps.lead_crowd, sizeof(double));
    inside(lo, lo + len, c->ps.lead_idx, sizeof(int32_t));
    inside(lo, lo + len, c->ps.lead_pos, sizeof(double));
    return front_end(&c->ps.front, lo, len, c->cfg.archive_capacity, c->cfg.max_iterations);
}

static void test_mopso_size_is_what_init_carves(void **state)
{
    static mopso_ctx_t c;
    int32_t d, k;
    (void)state;

    for (d = 0; d < NDIMS; ++d) {
        imoabc_grid_t g;
        unsigned char *gb = empty_grid(&g, dims[d].w, dims[d].h);
        for (k = 0; k < 3; ++k) {
            imoabc_mopso_config_default(&c.cfg);
            vary(k, &c.cfg.population, &c.cfg.archive_capacity, &c.cfg.max_iterations,
                 &c.cfg.rrt_max_nodes);
            c.g = &g;
            contract(&c, imoabc_mopso_size(&c.cfg), mopso_init, mopso_end);
        }
        free(gb);
    }
}

/* -- BOA* -- */

typedef struct {
    imoabc_boa_t boa;
    imoabc_boa_config_t cfg;
    const imoabc_grid_t *g;
} boa_ctx_t;

static imoabc_status_t boa_init(void *ctx, unsigned char *b, size_t len)
{
    boa_ctx_t *c = ctx;
    return imoabc_boa_init(&c->boa, &c->cfg, c->g, at(0.5, 0.5),
                           at(c->g->width - 0.5, c->g->height - 0.5), b, len);
}

static const unsigned char *boa_end(void *ctx, const unsigned char *lo, size_t len)
{
    const boa_ctx_t *c = ctx;
    size_t cells = (size_t)c->g->width * (size_t)c->g->height;
    inside(lo, lo + len, c->boa.h_cost, cells * sizeof(int64_t));
    inside(lo, lo + len, c->boa.g2_min, cells * sizeof(int64_t));
    inside(lo, lo + len, c->boa.dj_heap, cells * sizeof(int32_t));
    inside(lo, lo + len, c->boa.dj_pos, cells * sizeof(int32_t));
    inside(lo, lo + len, c->boa.nodes, (size_t)c->cfg.max_nodes * sizeof(imoabc_boa_node_t));
    inside(lo, lo + len, c->boa.open, (size_t)c->cfg.max_open * sizeof(imoabc_boa_open_t));
    inside(lo, lo + len, c->boa.solutions, (size_t)c->cfg.max_solutions * sizeof(int32_t));
    inside(lo, lo + len, c->boa.res_paths, (size_t)c->cfg.max_solutions * sizeof(imoabc_path_t));
    inside(lo, lo + len, c->boa.res_objs,
           (size_t)c->cfg.max_solutions * sizeof(imoabc_objectives_t));
    inside(lo, lo + len, c->boa.res_scratch,
           (size_t)c->cfg.max_solutions * sizeof(imoabc_objectives_t));
    return (const unsigned char *)(c->boa.res_scratch + c->cfg.max_solutions);
}

static void test_boa_size_is_what_init_carves(void **state)
{
    static const int32_t nodes[3] = {1, 1000, 100000}, open[3] = {1, 3001, 50000},
                         sols[3] = {1, 7, 4096};
    static boa_ctx_t c;
    int32_t d, k;
    (void)state;

    for (d = 0; d < NDIMS; ++d) {
        imoabc_grid_t g;
        unsigned char *gb = empty_grid(&g, dims[d].w, dims[d].h);
        for (k = 0; k < 3; ++k) {
            imoabc_boa_config_default(&c.cfg);
            c.cfg.max_nodes = nodes[k];
            c.cfg.max_open = open[k];
            c.cfg.max_solutions = sols[k];
            c.g = &g;
            contract(&c, imoabc_boa_size(&c.cfg, g.width, g.height), boa_init, boa_end);
        }
        free(gb);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_take_aligns_and_counts),
        cmocka_unit_test(test_take_refuses_before_forming_a_pointer),
        cmocka_unit_test(test_grid_size_is_what_init_carves),
        cmocka_unit_test(test_abc_size_is_what_init_carves),
        cmocka_unit_test(test_nsga2_size_is_what_init_carves),
        cmocka_unit_test(test_mopso_size_is_what_init_carves),
        cmocka_unit_test(test_boa_size_is_what_init_carves),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
