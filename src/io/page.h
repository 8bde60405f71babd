/* page.h - the lesson's web page, OUT/<lesson>/index.html, and the index
 * of every lesson's, OUT/index.html (docs/design.md, "Output (stable)").
 *
 * Both pages are built from what is in OUT when they are written, not from
 * what this one command made: a lesson page shows every run folder of the
 * lesson found there (so `kick run --run NAME` keeps the other runs on it),
 * and the index lists every lesson folder that has a page (so running the
 * lessons one by one gives a complete index). A run's heel strikes and end
 * come from its steps.csv and summary.txt, the frame counts from its picture
 * folders; only the frame clock (render.fps, render.slowdown) comes from the
 * settings, which the caller passes for the runs it just made (they may
 * differ from the lesson's by --set) and the lesson gives for the others.
 *
 * A page is self-contained: its style and script are inlined (assets/page/,
 * embedded at build time), every link is relative and nothing is loaded
 * from the network, so it works from file:// and from any static server.
 * Everything from the lesson file is escaped (io/html.h). Pages are written
 * atomically: a temporary file beside the page, renamed over it.
 */
#ifndef KICK_IO_PAGE_H
#define KICK_IO_PAGE_H

#include <stddef.h>

#include "io/commit.h"
#include "lesson/lesson.h"

/* Writes OUT/<L->stem>/index.html (the folder exists: the runs were
 * written into it). RUNS[i] (runs of L) was just made with the settings
 * PARAMS[i], i < N, which override the lesson's for the frame clock; N may
 * be 0. Returns 0, or -1 with a message (the earlier page then stays as it
 * was). */
int kick_page_write_lesson(const char *out_root, const struct kick_lesson *L,
                           const struct kick_run *const *runs,
                           const struct kick_params *params, size_t n, char *err,
                           size_t errlen);

/* Writes OUT/index.html: one entry per folder of OUT that holds a lesson
 * page, in name order, with its title and poster. Returns 0, or -1 with a
 * message. */
int kick_page_write_index(const char *out_root, char *err, size_t errlen);

#define KICK_PAGE_LIVE_NAME "kick-live.js" /* OUT's copy of the live panel's module */

/* Writes OUT/kick-live.js, the module the pages' live panel runs (kick's
 * WebAssembly build, docs/live.md), when this kick was built with
 * -Dlive=enabled and it differs from the one there; nothing otherwise (the
 * pages then say that their live panel is off, and why). The index calls
 * it. Returns 0, or -1 with a message. */
int kick_page_write_live(const char *out_root, char *err, size_t errlen);
/* The same within a commit (below): it goes in place with the pages. */
int kick_page_write_live_in(struct kick_commit *c, const char *out_root, char *err,
                            size_t errlen);

/* What `kick run` calls after it wrote a lesson's pictures: both pages,
 * when any of the N runs it made asked for pictures (render.pictures not
 * empty); otherwise only a page that is already there, as kick_page_refresh
 * (the runs' pictures it showed are gone). Returns 0, or -1 with a message. */
int kick_page_update(const char *out_root, const struct kick_lesson *L,
                     const struct kick_run *const *runs, const struct kick_params *params,
                     size_t n, char *err, size_t errlen);

/* What `kick fixpoint`, `kick sweep` and `kick run --no-pictures` call after
 * they wrote into OUT:
 * when OUT/<lesson>/index.html exists, both pages again (with the lesson's
 * settings for the frame clock), so the page shows the new fixpoint.csv or
 * sweep picture; nothing when the lesson has no page yet (only a run that
 * draws pictures makes one). Returns 0, or -1 with a message. */
int kick_page_refresh(const char *out_root, const struct kick_lesson *L, char *err,
                      size_t errlen);

/* ---- within a commit (io/commit.h) ----
 * The same three, for `kick run`: each page is written from what OUT will
 * hold once C is applied (the runs, side-by-side and removals C holds, read
 * where kick_commit_view says), and goes into C instead of in place, so the
 * runs and their pages are replaced together. C NULL: as above. */
int kick_page_update_in(struct kick_commit *c, const char *out_root,
                        const struct kick_lesson *L, const struct kick_run *const *runs,
                        const struct kick_params *params, size_t n, char *err, size_t errlen);
int kick_page_refresh_in(struct kick_commit *c, const char *out_root, const struct kick_lesson *L,
                         char *err, size_t errlen);
int kick_page_write_index_in(struct kick_commit *c, const char *out_root, char *err,
                             size_t errlen);

#endif
