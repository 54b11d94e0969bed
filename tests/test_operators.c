/* test_operators.c - the operators' random draws, against their expected
 * distributions (bounds of about seven standard deviations: a fixed seed
 * makes the test deterministic, the width keeps it honest). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "core/operators.h"

#define DRAWS 40000

/* Uniform on the disc: inside it, a quarter of the points within half the
 * radius (area), a quarter in each quadrant, centred. A sampler uniform in
 * the radius would put half of them within r / 2. */
static void test_disc_is_uniform(void **state)
{
    imoabc_rng_t rng;
    imoabc_point_t c;
    const double r = 3.0;
    int32_t i, inner = 0, quad[4] = {0, 0, 0, 0};
    double sx = 0.0, sy = 0.0;

    (void)state;
    imoabc_rng_seed(&rng, 42u, 1u);
    c.x = 10.0;
    c.y = -5.0;
    for (i = 0; i < DRAWS; ++i) {
        imoabc_point_t q = imoabc_draw_in_disc(&rng, c, r);
        double dx = q.x - c.x, dy = q.y - c.y;
        double d = sqrt(dx * dx + dy * dy);
        assert_true(d <= r * (1.0 + 1e-12));
        inner += d < 0.5 * r;
        quad[(dx >= 0.0 ? 1 : 0) + (dy >= 0.0 ? 2 : 0)] += 1;
        sx += dx;
        sy += dy;
    }
    assert_true(fabs((double)inner / DRAWS - 0.25) < 0.015);
    for (i = 0; i < 4; ++i) {
        assert_true(fabs((double)quad[i] / DRAWS - 0.25) < 0.015);
    }
    /* The mean of one coordinate has sd r / (2 sqrt(N)) = 0.0075. */
    assert_true(fabs(sx / DRAWS) < 0.05 && fabs(sy / DRAWS) < 0.05);
}

static void test_disc_of_radius_zero(void **state)
{
    imoabc_rng_t rng;
    imoabc_point_t c, q;

    (void)state;
    imoabc_rng_seed(&rng, 1u, 1u);
    c.x = 2.5;
    c.y = 7.0;
    q = imoabc_draw_in_disc(&rng, c, 0.0);
    assert_true(q.x == c.x && q.y == c.y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_disc_is_uniform),
        cmocka_unit_test(test_disc_of_radius_zero),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
