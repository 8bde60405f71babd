/* fuzz_shard.c - libFuzzer harness for the sweep merge's shard reader.
 *
 * `kick sweep --merge` reads every shard file with kick_sweep_read_shard;
 * here every input is such a file. Byte 0 picks the sweep's start mode
 * (initial, continue, fixpoint: the columns differ) and the split N (1..4),
 * byte 1 the shard K; the rest is the file's text, read into the small
 * sweep below (4 x 3 cells, every measure). The property: no crash, no
 * leak, no sanitizer report, no hang; a file is refused with a message, or
 * taken, and then it marked only cells of shard K, and what it read writes
 * out again (kick_sweep_write_rows, what the merge does next). */
#define _GNU_SOURCE /* fmemopen, open_memstream */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sweep.h"
#include "fuzz_shard.h"
#include "lesson/lesson.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char lesson_text[] =
    "[model]\nhip_mass = 1.0\nfoot_mass = 1e-7\ngravity = 1.0\nslope = 0.009\n"
    "[impact]\nrestitution = 0\n[events]\nmax_step_time = 10\n"
    "[run gait]\nphi1 = 0.2\ndphi1 = -0.2\nphi2 = 0.2\ndphi2 = 0.18\nsteps = 4\n"
    "duration = 40\n"
    "[sweep]\nx = model.slope 0.006 0.016 4\ny = run.dphi1 -0.23 -0.17 3\n"
    "measure = steps outcome lambda_max speed step_length energy_per_step "
    "cost_of_transport alpha settled foot_clearance_min\n";

static struct kick_lesson lesson;
static int loaded;

static const struct kick_lesson *the_lesson(void)
{
    if (!loaded) {
        struct kick_diags d = {0};
        if (kick_lesson_load_text("shard.lesson", lesson_text, sizeof lesson_text - 1, &lesson,
                                  &d))
            abort(); /* the harness's own lesson must be good */
        kick_diags_free(&d);
        loaded = 1;
    }
    return &lesson;
}

int kick_fuzz_shard_prepare(int mode, struct kick_sweep_result *r)
{
    const struct kick_lesson *L = the_lesson();
    struct kick_sweep sw = L->sweeps[0];
    static const enum kick_sweep_start starts[] = {
        KICK_SWEEP_START_INITIAL, KICK_SWEEP_START_CONTINUE, KICK_SWEEP_START_FIXPOINT};
    sw.start = starts[mode % 3];
    char err[256];
    return kick_sweep_prepare(&sw, &L->runs[0].params, "gait", r, err, sizeof err);
}

const struct kick_params *kick_fuzz_shard_base(void)
{
    return &the_lesson()->runs[0].params;
}

void kick_fuzz_shard_split(const uint8_t *data, int *mode, int *k, int *n)
{
    *mode = data[0] % 3;
    *n = 1 + (data[0] / 3) % 4;
    *k = 1 + data[1] % *n;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2)
        return 0;
    int mode, k, n;
    kick_fuzz_shard_split(data, &mode, &k, &n);
    struct kick_sweep_result r;
    if (kick_fuzz_shard_prepare(mode, &r))
        abort();
    unsigned char *seen = calloc(r.n_cells, 1);
    /* the text as a file, as the merge opens it; fmemopen of 0 bytes fails */
    static const char empty[1];
    FILE *f = size > 2 ? fmemopen((void *)(data + 2), size - 2, "r")
                       : fmemopen((void *)empty, sizeof empty, "r");
    if (!seen || !f)
        abort();
    char err[512] = "";
    const int rc = kick_sweep_read_shard(f, "fuzz.csv", k, n, &r, seen, err, sizeof err);
    fclose(f);
    if (rc != 0 && rc != -1)
        abort();
    if (rc == -1 && !err[0])
        abort(); /* refused without saying why */
    if (rc == 0) {
        for (size_t i = 0; i < r.n_cells; i++)
            if (seen[i] && kick_sweep_shard_of(&r, i, n) != k - 1)
                abort(); /* took a cell of another shard */
        char *text = NULL;
        size_t len = 0;
        FILE *out = open_memstream(&text, &len);
        if (!out)
            abort();
        kick_sweep_write_rows(out, &r, 0, 1);
        fclose(out);
        free(text);
    }
    free(seen);
    kick_sweep_result_free(&r);
    return 0;
}
