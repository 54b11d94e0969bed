/*
 * tests/support/point.h - P(x, y), a point in world units, so that tests
 * can write segments and paths inline.
 */
#ifndef IMOABC_TEST_POINT_H
#define IMOABC_TEST_POINT_H

#include "imoabc/grid.h"

static imoabc_point_t P(double x, double y)
{
    imoabc_point_t p;
    p.x = x;
    p.y = y;
    return p;
}

#endif /* IMOABC_TEST_POINT_H */
