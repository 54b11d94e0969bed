/*
 * core/robot/blend.h - the geometry of one corner blend (a circular arc
 * tangent to both legs) and its collision check; not installed. The fitting
 * loop that picks a radius per corner is in smooth.c.
 */
#ifndef IMOABC_CORE_ROBOT_BLEND_H
#define IMOABC_CORE_ROBOT_BLEND_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"

#define IMOABC_BLEND_PI 3.14159265358979323846
#define IMOABC_BLEND_REVERSAL_RAD 1e-9 /* a corner this close to pi cannot be blended */

/* One corner of a polyline: legs a -> v -> b. */
typedef struct {
    imoabc_point_t v;       /* the vertex */
    double ux_in, uy_in;    /* unit direction of the leg arriving at v */
    double ux_out, uy_out;  /* unit direction of the leg leaving v */
    double len_in, len_out; /* leg lengths, map units */
    double phi;             /* deflection, [0, pi] */
    double side;            /* +1 turning left (counter-clockwise), -1 right */
} imoabc_blend_corner_t;

/* A blend of radius r, sampled in m pieces of dtheta. */
typedef struct {
    double cx, cy;         /* centre */
    double r, theta0, dtheta, side;
    int32_t m;
    imoabc_point_t t1, t2; /* tangent points on the legs: samples 0 and m */
} imoabc_blend_arc_t;

/* The corner a -> v -> b; the three points must be distinct. */
void imoabc_blend_corner(imoabc_point_t a, imoabc_point_t v, imoabc_point_t b,
                         imoabc_blend_corner_t *c);

/* Tangent lengths of corner c: *t_min for radius min_radius, *t_want for
 * the largest radius max_radius (0: no cap), the deviation cap and both
 * legs allow, never below *t_min. 1 when a blend of radius min_radius fits
 * both legs, 0 when the corner cannot be blended (too short a leg, a
 * reversal). */
int32_t imoabc_blend_room(const imoabc_blend_corner_t *c, double min_radius, double max_radius,
                          double deviation, double *t_min, double *t_want);

/* Pieces of a blend of radius r over deflection phi: at most step of arc
 * and pi/8 of heading each, and so many that the tangent polygon stays
 * within 0.49 cells of the chords. As a double (it may be huge for a tiny
 * step); non-decreasing in r. */
double imoabc_blend_pieces(double r, double phi, double step, double resolution);

/* The blend of radius r at corner c in m >= 1 pieces. */
void imoabc_blend_arc(const imoabc_blend_corner_t *c, double r, int32_t m, imoabc_blend_arc_t *a);

/* Sample k (0 .. m) of a: t1, the points on the arc, t2. */
imoabc_point_t imoabc_blend_sample(const imoabc_blend_arc_t *a, int32_t k);

/* Heading of travel at sample k of a, radians (not wrapped). */
double imoabc_blend_heading(const imoabc_blend_arc_t *a, int32_t k);

/* 1 when the blend a may be driven from lead_in (the last point written)
 * to lead_out (the next vertex): the straight pieces lead_in -> t1 and
 * t2 -> lead_out, the chords between the samples and the polygon of the
 * tangents at the samples are all free by the grid's conservative
 * traversal. The arc lies between the chords and the tangent polygon, less
 * than half a cell apart, so no blocked cell can touch the arc without
 * touching one of them. The chords and the lead-in go through cache (they
 * are what is written, and the evaluation finds them there). */
int32_t imoabc_blend_free(const imoabc_grid_t *grid, const imoabc_blend_arc_t *a,
                          imoabc_point_t lead_in, imoabc_point_t lead_out,
                          imoabc_segcache_t *cache);

#endif
