/*
 * bench/homotopy.c - obstacle anchors and reduced crossing words
 * (bench/homotopy.h).
 */
#include "bench/homotopy.h"

#include <math.h>
#include <stddef.h>

/* The root of cell c's set. A parent never comes after its cell (joins
 * hang the later root under the earlier one), so roots are the sets'
 * first cells; path halving keeps chains short. */
static int32_t root_of(int32_t *parent, int32_t c)
{
    while (parent[c] != c) {
        parent[c] = parent[parent[c]];
        c = parent[c];
    }
    return c;
}

static void join(int32_t *parent, int32_t a, int32_t b)
{
    int32_t ra = root_of(parent, a), rb = root_of(parent, b);

    if (ra < rb) {
        parent[rb] = ra;
    } else {
        parent[ra] = rb;
    }
}

imoabc_status_t imoabc_bench_obstacle_anchors(const imoabc_grid_t *grid, int32_t min_cells,
                                              int32_t *work, imoabc_point_t *anchors,
                                              int32_t cap, int32_t *count)
{
    int32_t w, h, n, i, found = 0;
    int32_t *parent, *size;

    if (grid == NULL || work == NULL || count == NULL || (cap > 0 && anchors == NULL) ||
        !grid->finalized || min_cells < 1 || cap < 0) {
        return IMOABC_ERR_INVAL;
    }
    w = grid->width;
    h = grid->height;
    n = w * h;
    parent = work;
    size = work + n;
    /* Union-find over blocked cells, joining each with its blocked
     * neighbours already visited: west, south-west, south, south-east. */
    for (i = 0; i < n; ++i) {
        int32_t x = i % w, y = i / w;
        parent[i] = i;
        size[i] = 0;
        if (!grid->blocked[i]) {
            continue;
        }
        if (x > 0 && grid->blocked[i - 1]) {
            join(parent, i, i - 1);
        }
        if (y > 0) {
            if (x > 0 && grid->blocked[i - w - 1]) {
                join(parent, i, i - w - 1);
            }
            if (grid->blocked[i - w]) {
                join(parent, i, i - w);
            }
            if (x + 1 < w && grid->blocked[i - w + 1]) {
                join(parent, i, i - w + 1);
            }
        }
    }
    for (i = 0; i < n; ++i) {
        if (grid->blocked[i]) {
            size[root_of(parent, i)] += 1;
        }
    }
    for (i = 0; i < n; ++i) {
        if (!grid->blocked[i] || parent[i] != i || size[i] < min_cells) {
            continue;
        }
        if (found < cap) {
            double off = 1e-3 * (double)(found + 1) / ((double)cap + 1.0);
            int32_t cx = i % w, cy = i / w;
            anchors[found].x = grid->origin_x + ((double)cx + 0.5 + off) * grid->resolution;
            anchors[found].y = grid->origin_y + ((double)cy + 0.5) * grid->resolution;
        }
        ++found;
    }
    *count = found;
    return found > cap ? IMOABC_ERR_CAPACITY : IMOABC_OK;
}

/* Append letter to the reduced word, cancelling it against the last one
 * when they undo each other. 0, or -1 when the word is full. */
static int push_letter(int32_t *word, int32_t cap, int32_t *len, int32_t letter)
{
    if (*len > 0 && word[*len - 1] == -letter) {
        --*len;
        return 0;
    }
    if (*len >= cap) {
        return -1;
    }
    word[(*len)++] = letter;
    return 0;
}

imoabc_status_t imoabc_bench_homotopy_word(const imoabc_path_t *path,
                                           const imoabc_point_t *anchors, int32_t n,
                                           int32_t *word, int32_t cap, int32_t *len)
{
    int32_t s, k;

    if (path == NULL || len == NULL || (n > 0 && anchors == NULL) ||
        (cap > 0 && word == NULL) || n < 0 || cap < 0 || path->count < 2 ||
        path->count > IMOABC_MAX_PATH_POINTS) {
        return IMOABC_ERR_INVAL;
    }
    for (s = 0; s < path->count; ++s) {
        if (!isfinite(path->pt[s].x) || !isfinite(path->pt[s].y)) {
            return IMOABC_ERR_INVAL;
        }
    }
    *len = 0;
    for (s = 0; s + 1 < path->count; ++s) {
        imoabc_point_t p = path->pt[s], q = path->pt[s + 1];
        int32_t sign = q.x > p.x ? 1 : -1;
        /* The segment's crossings in the order it meets them: the rays it
         * crosses, taken by increasing parameter t, one pass per crossing
         * (a segment crosses few rays; n passes of n anchors at worst). */
        double last_t = -1.0;
        int32_t last_k = -1;
        for (;;) {
            double best_t = 2.0;
            int32_t best_k = -1;
            for (k = 0; k < n; ++k) {
                double ax = anchors[k].x, t, y;
                if ((p.x < ax) == (q.x < ax)) {
                    continue; /* both ends on one side of the ray's line */
                }
                t = (ax - p.x) / (q.x - p.x);
                y = p.y + t * (q.y - p.y);
                if (!(y < anchors[k].y)) {
                    continue; /* passes above the anchor */
                }
                /* The next crossing after (last_t, last_k), ties broken by
                 * the obstacle's index so that each is taken once. */
                if ((t > last_t || (t == last_t && k > last_k)) &&
                    (t < best_t || (t == best_t && k < best_k))) {
                    best_t = t;
                    best_k = k;
                }
            }
            if (best_k < 0) {
                break;
            }
            if (push_letter(word, cap, len, sign * (best_k + 1)) != 0) {
                return IMOABC_ERR_CAPACITY;
            }
            last_t = best_t;
            last_k = best_k;
        }
    }
    return IMOABC_OK;
}
