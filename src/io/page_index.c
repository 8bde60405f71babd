/* page_index.c - OUT/index.html, every lesson page in OUT; see page.h. */
#include "io/page.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/html.h"
#include "io/outdir.h"
#include "io/page_assets.h"
#include "io/page_file.h"

/* One lesson page found in OUT. */
struct index_entry {
    char name[64];    /* its folder (a safe name) */
    char *title;      /* from its kick-title, unescaped (malloc'd) */
    char *goal;       /* from its kick-goal, unescaped, or NULL */
    char poster[160]; /* its poster, relative to OUT, or "" */
};

/* The content of <meta name="NAME" content="..."> in PAGE, unescaped
 * (malloc'd), or NULL. */
static char *meta_content(const char *page, const char *name)
{
    char pat[64];
    snprintf(pat, sizeof pat, "<meta name=\"%s\" content=\"", name);
    const char *a = strstr(page, pat);
    if (!a)
        return NULL;
    a += strlen(pat);
    const char *b = strchr(a, '"');
    if (!b)
        return NULL;
    char *s = malloc((size_t)(b - a) + 1);
    if (!s)
        return NULL;
    memcpy(s, a, (size_t)(b - a));
    s[b - a] = '\0';
    return kick_html_unescape(s);
}

/* 1 when POSTER is RUN/poster.png with RUN a safe name and a regular file
 * there, inside the lesson folder LESSON_FD. */
static int poster_ok(const struct kick_commit *c, const char *stem, int lesson_fd,
                     const char *poster)
{
    const char *slash = strchr(poster, '/');
    if (!slash || strcmp(slash, "/poster.png") != 0 || slash - poster >= KICK_NAME_MAX)
        return 0;
    char run[KICK_NAME_MAX];
    snprintf(run, sizeof run, "%.*s", (int)(slash - poster), poster);
    if (!kick_safe_name(run))
        return 0;
    int fd = kick_page_dir_at(lesson_fd, kick_page_view(c, stem, run));
    if (fd < 0)
        return 0;
    int ok = kick_page_file_at(fd, "poster.png");
    close(fd);
    return ok;
}

static int entry_cmp(const void *a, const void *b)
{
    return strcmp(((const struct index_entry *)a)->name, ((const struct index_entry *)b)->name);
}

/* The lesson pages in OUT (OUT_FD), sorted by folder; *n of them. */
static struct index_entry *find_pages(const struct kick_commit *c, int out_fd, size_t *n)
{
    *n = 0;
    int fd = dup(out_fd);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return NULL;
    }
    struct index_entry *es = NULL;
    size_t cap = 0;
    const struct dirent *e;
    while ((e = readdir(d))) {
        if (!kick_safe_name(e->d_name))
            continue;
        int lfd = kick_page_dir_at(out_fd, e->d_name);
        if (lfd < 0)
            continue;
        char *page = kick_page_read_at(lfd, kick_page_view(c, e->d_name, KICK_PAGE_NAME));
        /* only pages kick wrote */
        if (page && strstr(page, "<meta name=\"generator\" content=\"kick\">")) {
            if (*n == cap) {
                size_t ncap = cap ? 2 * cap : 16;
                struct index_entry *g = realloc(es, ncap * sizeof *g);
                if (!g) {
                    free(page);
                    close(lfd);
                    break;
                }
                es = g;
                cap = ncap;
            }
            struct index_entry *x = &es[(*n)++];
            memset(x, 0, sizeof *x);
            memcpy(x->name, e->d_name, strlen(e->d_name) + 1); /* safe: at most 63 bytes */
            x->title = meta_content(page, "kick-title");
            x->goal = meta_content(page, "kick-goal");
            char *poster = meta_content(page, "kick-poster");
            if (poster && poster_ok(c, e->d_name, lfd, poster))
                snprintf(x->poster, sizeof x->poster, "%s/%s", x->name, poster);
            free(poster);
        }
        free(page);
        close(lfd);
    }
    closedir(d);
    if (*n > 1)
        qsort(es, *n, sizeof *es, entry_cmp);
    return es;
}

/* The first sentence of S, escaped: up to a full stop followed by a blank
 * and a capital letter (so "Eq. 1" and "0.5 m" do not end it), or the end. */
static void write_first_sentence(FILE *f, const char *s)
{
    const char *stop = s;
    while ((stop = strstr(stop, ". ")) && !(stop[2] >= 'A' && stop[2] <= 'Z'))
        stop++;
    size_t n = stop ? (size_t)(stop - s) + 1 : strlen(s);
    char *c = malloc(n + 1);
    if (!c)
        return;
    memcpy(c, s, n);
    c[n] = '\0';
    kick_html_text(f, c);
    free(c);
}

int kick_page_write_index(const char *out_root, char *err, size_t errlen)
{
    return kick_page_write_index_in(NULL, out_root, err, errlen);
}

int kick_page_write_index_in(struct kick_commit *c, const char *out_root, char *err,
                             size_t errlen)
{
    int fd = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot open the output folder: %s", out_root, strerror(errno));
        return -1;
    }
    size_t n;
    struct index_entry *es = find_pages(c, fd, &n);
    char shown[KICK_PATH_MAX];
    snprintf(shown, sizeof shown, "%s/%s", out_root, KICK_PAGE_NAME);
    struct kick_page_file pf;
    int rc = kick_page_file_begin(fd, shown, &pf, err, errlen);
    if (rc == 0) {
        FILE *f = pf.f;
        fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
              "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
              "<meta name=\"generator\" content=\"kick\">\n<title>kick: the lessons</title>\n", f);
        fprintf(f, "<style>\n%s</style>\n</head>\n<body>\n", kick_page_css);
        fputs("<header class=\"band\">\n<h1>The lessons</h1>\n</header>\n<main>\n", f);
        if (n == 0)
            fputs("<p class=\"muted\">No lesson has a page here yet: <code>kick run "
                  "LESSON</code> makes one.</p>\n", f);
        fputs("<ul class=\"lessons\">\n", f);
        for (size_t i = 0; i < n; i++) {
            const struct index_entry *x = &es[i];
            const char *title = x->title && x->title[0] ? x->title : x->name;
            fprintf(f, "<li class=\"card lesson\"><a href=\"%s/index.html\">", x->name);
            if (x->poster[0]) {
                fprintf(f, "<img src=\"%s\" loading=\"lazy\" alt=\"Poster of lesson ", x->poster);
                kick_html_text(f, title);
                fputs("\">", f);
            }
            fputs("<h2>", f);
            kick_html_text(f, title);
            fputs("</h2>", f);
            if (x->goal) {
                fputs("<p>", f);
                write_first_sentence(f, x->goal);
                fputs("</p>", f);
            }
            fputs("</a></li>\n", f);
        }
        fputs("</ul>\n</main>\n<footer>Made by kick: every lesson page in this folder, "
              "listed again by each <code>kick run</code>.</footer>\n</body>\n</html>\n", f);
        rc = kick_page_file_stage(&pf, c, "", err, errlen);
    }
    for (size_t i = 0; i < n; i++) {
        free(es[i].title);
        free(es[i].goal);
    }
    free(es);
    return rc == 0 ? kick_page_write_live_in(c, out_root, err, errlen) : rc;
}
