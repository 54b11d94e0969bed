/* rrt_index.c - exact nearest-neighbour search over a growing RRT. */
#include "core/operators/rrt_index.h"

#include <math.h>

/* Below this many nodes a linear scan is cheaper than visiting bins. */
#define LINEAR_NODES 64

static int32_t clamp_bin(int32_t i)
{
    return i < 0 ? 0 : (i >= IMOABC_RRT_BUCKETS ? IMOABC_RRT_BUCKETS - 1 : i);
}

/* The bin holding (x, y); points off the map go to the nearest edge bin.
 * Truncation is floor for the points that matter (x >= x0), and rounds the
 * others towards bin 0, where the clamp puts them anyway. */
static void bin_of(const imoabc_rrt_index_t *ix, double x, double y, int32_t *bx, int32_t *by)
{
    *bx = clamp_bin((int32_t)((x - ix->x0) * ix->inv_bw));
    *by = clamp_bin((int32_t)((y - ix->y0) * ix->inv_bh));
}

void imoabc_rrt_index_init(imoabc_rrt_index_t *ix, int32_t *bins, double x0, double y0,
                           double w, double h)
{
    int32_t b;

    ix->head = bins;
    ix->bw = w / (double)IMOABC_RRT_BUCKETS;
    ix->bh = h / (double)IMOABC_RRT_BUCKETS;
    ix->inv_bw = 1.0 / ix->bw;
    ix->inv_bh = 1.0 / ix->bh;
    ix->x0 = x0;
    ix->y0 = y0;
    ix->lox = IMOABC_RRT_BUCKETS;
    ix->hix = -1;
    ix->loy = IMOABC_RRT_BUCKETS;
    ix->hiy = -1;
    for (b = 0; b < IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS; ++b) {
        bins[b] = -1;
    }
}

void imoabc_rrt_index_add(imoabc_rrt_index_t *ix, imoabc_rrt_node_t *nodes, int32_t k)
{
    int32_t bx, by;

    bin_of(ix, nodes[k].x, nodes[k].y, &bx, &by);
    nodes[k].next = ix->head[by * IMOABC_RRT_BUCKETS + bx];
    ix->head[by * IMOABC_RRT_BUCKETS + bx] = k;
    ix->lox = bx < ix->lox ? bx : ix->lox;
    ix->hix = bx > ix->hix ? bx : ix->hix;
    ix->loy = by < ix->loy ? by : ix->loy;
    ix->hiy = by > ix->hiy ? by : ix->hiy;
}

/* Offer every node of bin (x, y) against the best so far. The guard bounds
 * the walk of a list that is, by construction, never longer than the tree. */
static void scan_bin(const imoabc_rrt_index_t *ix, const imoabc_rrt_node_t *nodes, int32_t x,
                     int32_t y, imoabc_point_t q, double *best, int32_t *bi)
{
    int32_t k = ix->head[y * IMOABC_RRT_BUCKETS + x], guard;

    for (guard = 0; k >= 0 && guard <= IMOABC_MAX_RRT_NODES; ++guard) {
        double dx = nodes[k].x - q.x, dy = nodes[k].y - q.y;
        double dd = dx * dx + dy * dy;
        if (dd < *best) {
            *best = dd;
            *bi = k;
        }
        k = nodes[k].next;
    }
}

static int32_t max3(int32_t a, int32_t b, int32_t c)
{
    int32_t m = a > b ? a : b;
    return m > c ? m : c;
}

int32_t imoabc_rrt_index_nearest(const imoabc_rrt_index_t *ix, const imoabc_rrt_node_t *nodes,
                                 int32_t count, imoabc_point_t q, double *d2)
{
    double best = HUGE_VAL, ex, ey;
    int32_t qx, qy, r, r_in, r_out, bi = 0;

    if (count <= LINEAR_NODES) {
        int32_t i;
        for (i = 0; i < count; ++i) {
            double dx = nodes[i].x - q.x, dy = nodes[i].y - q.y;
            double dd = dx * dx + dy * dy;
            if (dd < best) {
                best = dd;
                bi = i;
            }
        }
        *d2 = best;
        return bi;
    }
    bin_of(ix, q.x, q.y, &qx, &qy);
    /* How far q lies inside its bin from the nearer edge, per axis: the
     * bins of ring r and beyond are at least (r - 1) bins plus that away.
     * A q off the map (clamped to an edge bin) gets a negative margin,
     * which only makes the bound weaker. */
    ex = q.x - (ix->x0 + (double)qx * ix->bw);
    ex = ex < ix->bw - ex ? ex : ix->bw - ex;
    ey = q.y - (ix->y0 + (double)qy * ix->bh);
    ey = ey < ix->bh - ey ? ey : ix->bh - ey;
    /* Rings nearer than r_in miss the box; rings beyond r_out lie past it. */
    r_in = max3(max3(ix->lox - qx, qx - ix->hix, 0), ix->loy - qy, qy - ix->hiy);
    r_out = max3(max3(qx - ix->lox, ix->hix - qx, 0), qy - ix->loy, ix->hiy - qy);
    for (r = r_in; r <= r_out; ++r) {
        int32_t y, ylo, yhi;
        /* A bin of ring r is r - 1 whole bins away from q's own bin, so no
         * node in ring r or beyond is nearer than dmin. */
        if (r >= 1) {
            double dx = ex + (double)(r - 1) * ix->bw, dy = ey + (double)(r - 1) * ix->bh;
            double dmin = dx < dy ? dx : dy;
            if (dmin > 0.0 && best <= dmin * dmin) {
                break;
            }
        }
        ylo = qy - r > ix->loy ? qy - r : ix->loy;
        yhi = qy + r < ix->hiy ? qy + r : ix->hiy;
        for (y = ylo; y <= yhi; ++y) {
            if (y == qy - r || y == qy + r) {
                /* The ring's top and bottom rows, clipped to the box. */
                int32_t x, xlo = qx - r > ix->lox ? qx - r : ix->lox;
                int32_t xhi = qx + r < ix->hix ? qx + r : ix->hix;
                for (x = xlo; x <= xhi; ++x) {
                    scan_bin(ix, nodes, x, y, q, &best, &bi);
                }
            } else {
                /* Its sides: the two end bins of the row, when in the box. */
                if (qx - r >= ix->lox) {
                    scan_bin(ix, nodes, qx - r, y, q, &best, &bi);
                }
                if (qx + r <= ix->hix) {
                    scan_bin(ix, nodes, qx + r, y, q, &best, &bi);
                }
            }
        }
    }
    *d2 = best;
    return bi;
}
