/* helpers.h - running kick from the CLI tests: the binary and source root
 * from the environment (KICK_BIN, KICK_SOURCE_ROOT), a scratch folder per
 * test program, small file helpers, a shell runner and the small lessons
 * the output tests share. Included by one test file each. */
#ifndef KICK_TESTS_CLI_HELPERS_H
#define KICK_TESTS_CLI_HELPERS_H

#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "kick_config.h"

static const char *kick_bin, *src_root;
static char tmp_root[256];

/* Runs kick with ARGS (a shell-quoted string); returns its exit status and
 * leaves stdout and stderr in *out and *err (malloc'd). */
static inline int kick(char **out, char **err, const char *fmt, ...)
{
    char args[2048], cmd[4096], fo[300], fe[300];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    snprintf(fo, sizeof fo, "%s/stdout", tmp_root);
    snprintf(fe, sizeof fe, "%s/stderr", tmp_root);
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s >'%s' 2>'%s' </dev/null", src_root, kick_bin,
             args, fo, fe);
    int st = system(cmd);
    const char *files[2] = {fo, fe};
    char **bufs[2] = {out, err};
    for (int i = 0; i < 2; i++) {
        if (!bufs[i])
            continue;
        FILE *f = fopen(files[i], "rb");
        assert_non_null(f);
        fseek(f, 0, SEEK_END);
        long n = ftell(f);
        rewind(f);
        *bufs[i] = calloc(1, (size_t)n + 1);
        assert_int_equal(fread(*bufs[i], 1, (size_t)n, f), (size_t)n);
        fclose(f);
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static inline char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = calloc(1, (size_t)n + 1);
    if (fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    return b;
}

static inline void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static inline int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    return n;
}

/* Runs the shell command FMT in the source root; returns its exit status
 * (output to OUT_FILE/ERR_FILE in tmp_root, read back like kick()'s). */
static inline int sh(char **out, char **err, const char *fmt, ...)
{
    char body[10000], cmd[11000], fo[300], fe[300];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    snprintf(fo, sizeof fo, "%s/stdout", tmp_root);
    snprintf(fe, sizeof fe, "%s/stderr", tmp_root);
    snprintf(cmd, sizeof cmd, "cd '%s' && (%s) >'%s' 2>'%s' </dev/null", src_root, body, fo, fe);
    int st = system(cmd);
    if (out)
        *out = slurp(fo);
    if (err)
        *err = slurp(fe);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* A lesson at tmp_root/NAME.lesson with TEXT; its path into path. */
static inline void lesson_file(char *path, size_t n, const char *name, const char *text)
{
    snprintf(path, n, "%s/%s.lesson", tmp_root, name);
    write_file(path, text);
}

/* The walker of the small test lessons below (Garcia's, scaled units) and a
 * run NAME of it that takes two steps. */
#define QUICK_WALKER                                                                     \
    "[model]\nhip_mass = 1.0\nfoot_mass = 1e-7\ngravity = 1.0\nslope = 0.009\n"            \
    "[impact]\nrestitution = 0\n[events]\nmax_step_time = 10\n"
#define QUICK_RUN(name)                                                                  \
    "[run " name "]\nsteps = 2\nduration = 8\nphi1 = 0.2\ndphi1 = -0.2\nphi2 = 0.2\n"      \
    "dphi2 = 0.18\n"

/* Small pictures for the side-by-side tests: the slide's frames, the
 * poster and, in a build with video, slide.mp4. */
#if KICK_HAVE_VIDEO
#define QUICK_SLIDES "[render]\nwidth = 64\nheight = 64\nfps = 10\npictures = slide poster mp4\n"
#else
#define QUICK_SLIDES "[render]\nwidth = 64\nheight = 64\nfps = 10\npictures = slide poster\n"
#endif

static inline int setup(void **state)
{
    (void)state;
    kick_bin = getenv("KICK_BIN");
    src_root = getenv("KICK_SOURCE_ROOT");
    if (!kick_bin || !src_root)
        return -1;
    snprintf(tmp_root, sizeof tmp_root, "/tmp/kick-cli-XXXXXX");
    return mkdtemp(tmp_root) ? 0 : -1;
}

static inline int teardown(void **state)
{
    (void)state;
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp_root);
    return system(cmd) == 0 ? 0 : -1;
}

#endif
