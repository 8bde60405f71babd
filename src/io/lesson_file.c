/* lesson_file.c - a lesson file read from disk (see lesson_file.h). */
#include "io/lesson_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Reads PATH whole into *buf, NUL-terminated after its *n bytes: at most
 * KICK_LESSON_MAX_BYTES + 1 of them, so that the parser can tell a file
 * that is too long (not a regular file, or one that grew) as it tells one
 * with NUL bytes. 0, or -1 with why not (the message's text) in ERR. */
static int read_file(const char *path, char **buf, size_t *n, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open the file: %s; check the path", strerror(errno));
        return -1;
    }
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "this is a folder, not a lesson file: give the path of a .lesson "
                              "file");
        fclose(f);
        return -1;
    }
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > KICK_LESSON_MAX_BYTES) {
        snprintf(err, errlen, "the file is %.1f MiB; a lesson is at most 1 MiB: split it into "
                              "several lessons",
                 (double)st.st_size / (1024.0 * 1024.0));
        fclose(f);
        return -1;
    }
    char *b = malloc(KICK_LESSON_MAX_BYTES + 2);
    if (!b) {
        snprintf(err, errlen, "out of memory while reading the lesson");
        fclose(f);
        return -1;
    }
    *n = fread(b, 1, KICK_LESSON_MAX_BYTES + 1, f);
    const int failed = ferror(f);
    const int e = errno;
    fclose(f);
    if (failed) {
        snprintf(err, errlen, "cannot read the file: %s; check that it is a readable text file",
                 strerror(e));
        free(b);
        return -1;
    }
    b[*n] = '\0';
    *buf = b;
    return 0;
}

int kick_lesson_load_with(const char *path, const struct kick_load_options *o,
                          struct kick_lesson *out, struct kick_diags *diags)
{
    char *text = NULL, err[512];
    size_t n = 0;
    if (read_file(path, &text, &n, err, sizeof err)) {
        memset(out, 0, sizeof *out);
        kick_diags_add(diags, path, 0, "%s", err);
        return 1;
    }
    const int errors = kick_lesson_load_text_with(path, text, n, o, out, diags);
    free(text);
    return errors;
}

int kick_lesson_load(const char *path, struct kick_lesson *out, struct kick_diags *diags)
{
    return kick_lesson_load_with(path, NULL, out, diags);
}
