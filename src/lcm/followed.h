/*
 * src/lcm/followed.h - the path a robot was told to follow, as a Pareto set
 * names it (pareto_set_t.follow_index): the member's curve when the set
 * carries curves (straight pieces and circular arcs between its samples),
 * else its polyline; and the distance of a point from it. The reports of a
 * run read from an LCM log (imoabc-render --tracking-png, track-report)
 * measure the cross-track error with it, from the robot's poses, not from
 * what the tracker believed.
 *
 * Memory: the caller gives the arrays (cap points each) and keeps them as
 * long as the struct. Units are the map's (world units).
 */
#ifndef IMOABC_LCM_FOLLOWED_H
#define IMOABC_LCM_FOLLOWED_H

#include <stdint.h>

#include "imoabc_pareto_set_t.h"

typedef struct {
    double *x, *y;  /* the points, world units */
    double *k;      /* curvature of the piece from point i to i + 1, 1 / world unit,
                       positive turning left; 0 on straight pieces and polylines */
    int32_t cap;    /* room in x, y, k */
    int32_t n;      /* points, 0 before the first set that names a member */
    int32_t kept;   /* kept corners of a curve (interior samples flagged), 0 for a polyline */
} imoabc_followed_t;

/* An empty path over the caller's arrays. */
void imoabc_followed_init(imoabc_followed_t *f, double *x, double *y, double *k, int32_t cap);

/* The member set m tells the robot to follow: 1 when f now holds it, 0
 * when m names none (follow_index -1 or out of range: f unchanged), -1 when
 * it has more than cap points (f unchanged). m must have passed the wire
 * check (its counts agree with its arrays). */
int imoabc_followed_from_set(imoabc_followed_t *f, const imoabc_pareto_set_t *m);

/* The distance from (x, y) to the path, world units: to the nearest piece
 * (the arc of a curve's piece, the chord where it has none). NaN before a
 * path is held. */
double imoabc_followed_distance(const imoabc_followed_t *f, double x, double y);

/* The length of the path along its pieces (arcs as arcs), world units. */
double imoabc_followed_length(const imoabc_followed_t *f);

#endif /* IMOABC_LCM_FOLLOWED_H */
