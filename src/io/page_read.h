/* page_read.h - what the lesson page knows of OUT (inside io/: page.c's).
 *
 * page_read.c reads a lesson's outputs back (its run folders' summary.txt,
 * fixpoint.csv, steps.csv and picture folders, its sweeps and its answer key)
 * into a struct page_lesson; page.c writes the page from it.
 */
#ifndef KICK_IO_PAGE_READ_H
#define KICK_IO_PAGE_READ_H

#include <stddef.h>

#include "io/commit.h"
#include "lesson/lesson.h"

#define MAX_KV 256          /* summary.txt lines kept */
#define MAX_FIX 16          /* fixpoint.csv columns kept */

/* Files of a run folder the page shows or links to, in the order of its
 * list; the names are io/paths.h's. */
enum run_file {
    RF_STEPS,
    RF_TRAJECTORY,
    RF_SUMMARY,
    RF_FIXPOINT,
    RF_POSTER,
    RF_ENERGY,
    RF_FIXPOINT_PNG,
    RF_MP4,
    RF_WEBM,
    RF_GIF,
    RF_COUNT
};


/* Picture sequences, in the order the player offers them. */
enum view { VIEW_SLIDE, VIEW_WALKER, VIEW_PHASE, VIEW_ANGLES, VIEW_COUNT };

/* One `key = value` line of summary.txt, or one column of fixpoint.csv. */
struct kv {
    const char *key;   /* points into the file's text */
    const char *value; /* likewise, trimmed */
};

/* A heel strike as steps.csv gives it. */
struct strike {
    int step;  /* 1 for the first strike */
    double t;  /* s of simulated time */
};

/* What OUT holds of one run of the lesson. */
struct page_run {
    const char *name;             /* the run's name (a safe folder name) */
    const struct kick_params *p;  /* its settings: as just made, or the lesson's */
    struct kick_params shown;     /* those with the pictures the run draws (kick_run's
                                     pictures for a run not made now: a command that reads
                                     the lesson without pictures has none in p) */
    int present;                  /* OUT/<lesson>/<run>/ is a folder */
    int has[RF_COUNT];            /* which of kick_page_run_file_name it holds */
    long frames[VIEW_COUNT];      /* frame_00001.png ... in each picture folder, 0: none */
    char *summary;                /* summary.txt's text (owns kv's strings), or NULL */
    struct kv kv[MAX_KV];         /* its lines */
    size_t n_kv;
    char *fixpoint;               /* fixpoint.csv's text (owns fix's strings), or NULL */
    struct kv fix[MAX_FIX];       /* header names with the first row's values */
    size_t n_fix;
    int fix_stale;                /* fixpoint.csv was found at other settings than the run's
                                     summary.txt records (gait_settings_hash) */
    struct strike *strikes;       /* from steps.csv, in order */
    size_t n_strikes;
    int fell;                     /* outcome = fell */
    double t_end;                 /* s, from summary.txt (0 when absent) */
};

/* What OUT holds of the lesson as a whole. */
struct page_lesson {
    const struct kick_lesson *L;
    struct page_run runs[KICK_MAX_RUNS]; /* in the lesson's order */
    size_t n_runs;
    long slide_frames;          /* OUT/<lesson>/slide/ frames */
    int has_video[3];           /* slide.mp4, slide.webm, slide.gif at the lesson level */
    int sweep_png[KICK_MAX_SWEEPS]; /* sweep folder i has sweep.png */
    int sweep_csv[KICK_MAX_SWEEPS]; /* ... and sweep.csv */
    char *answers;              /* the lesson's answer key (its Markdown), or NULL */
};

/* The file names of enum run_file (io/paths.h's), the picture folders of enum
 * view and their labels on the page. */
extern const char *const kick_page_run_file_name[RF_COUNT];
extern const char *const kick_page_view_dir[VIEW_COUNT];
extern const char *const kick_page_view_label[VIEW_COUNT];

/* The name of a picture folder's first frame (KICK_FILE_FRAME's frame 1),
 * what the page links a folder by. */
void kick_page_first_frame(char *buf, size_t n);

/* The value of KEY among KV's N, or NULL. */
const char *kick_page_kv_get(const struct kv *kv, size_t n, const char *key);

/* The folder of sweep S in OUT/<lesson> (its name's, or sweep/). */
void kick_page_sweep_dir(const struct kick_sweep *s, char *buf, size_t n);

/* Fills PL with what OUT/<lesson> (LESSON_FD) holds of lesson L's N runs
 * RUNS at their settings PARAMS. */
void kick_page_read_lesson(int lesson_fd, const struct kick_commit *c,
                           const struct kick_lesson *L, const struct kick_run *const *runs,
                           const struct kick_params *params, size_t n, struct page_lesson *pl);

/* Frees what kick_page_read_lesson allocated in PL. */
void kick_page_free_lesson(struct page_lesson *pl);

#endif
