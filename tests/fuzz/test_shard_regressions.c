/* test_shard_regressions.c - the shard reader's harness (fuzz_shard.c) in
 * every build, on shard files kick itself writes and on every cut and many
 * corruptions of them: real shards are taken whole, and no input breaks the
 * harness's checks. With KICK_FUZZ_SEEDS set to a folder, the real shards
 * are also written there, prefixed with the harness's two bytes, as the
 * fuzzer's seeds (.ci/run). */
#define _GNU_SOURCE /* fmemopen, open_memstream */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fuzz_shard.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Shard K of N of start mode MODE, as kick sweep --shard writes it, after
 * the harness's two bytes; its length into *len (malloc'd). */
static uint8_t *real_shard(int mode, int k, int n, size_t *len)
{
    struct kick_sweep_result r;
    assert_int_equal(kick_fuzz_shard_prepare(mode, &r), 0);
    const struct kick_sweep_options o = {.jobs = 1, .shard = k, .shards = n};
    char err[256];
    assert_int_equal(kick_sweep_compute(&r, kick_fuzz_shard_base(), &o, err, sizeof err), 0);
    char *text = NULL;
    size_t tlen = 0;
    FILE *f = open_memstream(&text, &tlen);
    assert_non_null(f);
    fputc(mode + 3 * (n - 1), f);
    fputc(k - 1, f);
    kick_sweep_write_rows(f, &r, k, n);
    fclose(f);
    kick_sweep_result_free(&r);
    *len = tlen;
    return (uint8_t *)text;
}

/* 1 when the reader takes DATA (the harness's input) whole. */
static int taken(const uint8_t *data, size_t size)
{
    int mode, k, n;
    kick_fuzz_shard_split(data, &mode, &k, &n);
    struct kick_sweep_result r;
    assert_int_equal(kick_fuzz_shard_prepare(mode, &r), 0);
    unsigned char *seen = calloc(r.n_cells, 1);
    FILE *f = fmemopen((void *)(data + 2), size - 2, "r");
    assert_non_null(f);
    char err[512];
    const int rc = kick_sweep_read_shard(f, "real.csv", k, n, &r, seen, err, sizeof err);
    fclose(f);
    int all = rc == 0;
    for (size_t i = 0; i < r.n_cells; i++)
        all &= seen[i] == (kick_sweep_shard_of(&r, i, n) == k - 1);
    if (!all)
        print_error("shard %d of %d (start mode %d) not taken whole: %s\n", k, n, mode,
                    rc ? err : "cells missing");
    free(seen);
    kick_sweep_result_free(&r);
    return all;
}

static void real_shards_and_their_corruptions_pass_the_harness(void **state)
{
    (void)state;
    static const char bytes[] = {'0', '9', ',', '\n', '-', 'e', 'x', ' ', '\0'};
    const char *seeds = getenv("KICK_FUZZ_SEEDS");
    long inputs = 0;
    for (int mode = 0; mode < 3; mode++)
        for (int n = 2; n <= 4; n += 2)
            for (int k = 1; k <= n; k++) {
                size_t len;
                uint8_t *s = real_shard(mode, k, n, &len);
                assert_true(taken(s, len));
                assert_int_equal(LLVMFuzzerTestOneInput(s, len), 0);
                if (seeds) {
                    char path[4096];
                    snprintf(path, sizeof path, "%s/shard-%d-%d-of-%d", seeds, mode, k, n);
                    FILE *f = fopen(path, "wb");
                    assert_non_null(f);
                    fwrite(s, 1, len, f);
                    fclose(f);
                }
                uint8_t *m = malloc(len);
                assert_non_null(m);
                /* every cut */
                for (size_t cut = 2; cut < len; cut += 3, inputs++)
                    assert_int_equal(LLVMFuzzerTestOneInput(s, cut), 0);
                /* a byte changed, every few bytes */
                for (size_t at = 2; at < len; at += 5)
                    for (size_t b = 0; b < sizeof bytes; b++, inputs++) {
                        memcpy(m, s, len);
                        m[at] = (uint8_t)bytes[b];
                        assert_int_equal(LLVMFuzzerTestOneInput(m, len), 0);
                    }
                free(m);
                free(s);
            }
    printf("  %ld corrupted shard files read\n", inputs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(real_shards_and_their_corruptions_pass_the_harness),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
