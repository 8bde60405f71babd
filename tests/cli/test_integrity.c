/* test_integrity.c - issue 35 as a user meets it: nothing lost, nothing
 * half-done. Sweeps that merge whole and say truly what a shard holds,
 * runs that commit all or none, work with a bound, provenance that is
 * true. (The merge over every measure and start mode is
 * tests/analysis/test_sweep.c's.) */
#include <signal.h>
#include <sys/stat.h>

#include "helpers.h"

/* The small sweep of tests/analysis/sweep-small.lesson, 4 x 3 cells. */
#define SMALL_SWEEP(start)                                                               \
    QUICK_WALKER "[run gait]\nphi1 = 0.2\ndphi1 = -0.2\nphi2 = 0.2\ndphi2 = 0.18\n"       \
                 "steps = 12\nduration = 100\n"                                           \
                 "[sweep]\nx = model.slope 0.006 0.016 4\ny = run.dphi1 -0.23 -0.17 3\n"  \
                 "start = " start "\n"

/* ---- sweeps ---------------------------------------------------------------- */

/* With start = continue a shard takes whole rows: the banner counts the
 * cells it computes (a row of 4, or none for the fourth of four shards of
 * three rows), and no rate is made up for a shard that computed none. */
static void continue_shard_banner_counts_the_cells_it_computes(void **state)
{
    (void)state;
    char lesson[600], *out = NULL;
    lesson_file(lesson, sizeof lesson, "banner", SMALL_SWEEP("continue"));
    assert_int_equal(kick(&out, NULL, "sweep '%s' --shard 1/4 --out '%s/b'", lesson, tmp_root),
                     0);
    if (!strstr(out, "shard 1 of 4 (4 of 12 cells: 1 of the 3 rows, as start = continue "
                     "takes whole rows)")
        || !strstr(out, "\n  4 cells, "))
        fail_msg("%s", out);
    free(out);
    assert_int_equal(kick(&out, NULL, "sweep '%s' --shard 4/4 --out '%s/b'", lesson, tmp_root),
                     0);
    if (!strstr(out, "shard 4 of 4 (0 of 12 cells: 0 of the 3 rows") || strstr(out, "cells/s"))
        fail_msg("%s", out);
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(continue_shard_banner_counts_the_cells_it_computes),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
