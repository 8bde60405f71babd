/* paths.h - the name of every file and folder kick writes
 * (docs/design.md, "Output (stable)").
 *
 *   OUT/index.html                          every lesson's page
 *   OUT/<stem>/                             one lesson (stem: the file name
 *                                           without folder and extension)
 *     index.html                            the lesson's page
 *     slide/frame_00001.png ...             the runs side by side
 *     slide.mp4, slide.webm, slide.gif      the same as videos
 *     poster.png                            the lesson's still
 *     sweep/, sweep-NAME/                   a sweep's sweep.csv, sweep.png
 *     sweep-shards/K-of-N/sweep-K-of-N.csv  one shard of [sweep]
 *     sweep-NAME-shards/K-of-N/...          one shard of [sweep NAME]
 *     <run>/                                one run:
 *       steps.csv, trajectory.csv, summary.txt   kick run
 *       fixpoint.csv                              kick fixpoint (kept by run)
 *       walker/ phase/ angles/ slide/ frame_00001.png ...
 *       poster.png, energy.png, slide.mp4, slide.webm, slide.gif
 *
 * Everything a command writes sits in one folder that only that command
 * writes (kick_outdir swaps it in whole), so two commands never write into
 * each other's folder as long as no run is named like a lesson-level entry:
 * kick_path_reserved_run_name refuses those names, and `kick check` reports
 * them at the run's line.
 *
 * This header includes nothing of kick's, so any layer that writes files
 * (render for its frames, too) can take the names from here.
 */
#ifndef KICK_PATHS_H
#define KICK_PATHS_H

#include <stddef.h>

/* ---- files and folders of a run: OUT/<stem>/<run>/ ---- */
#define KICK_FILE_STEPS "steps.csv"
#define KICK_FILE_TRAJECTORY "trajectory.csv"
#define KICK_FILE_SUMMARY "summary.txt"
#define KICK_FILE_FIXPOINT "fixpoint.csv"
#define KICK_FILE_FIXPOINT_PNG "fixpoint.png"
#define KICK_GAIT_HASH_KEY "gait_settings_hash" /* summary.txt key, fixpoint.csv column */
#define KICK_FILE_POSTER "poster.png"
#define KICK_FILE_ENERGY "energy.png" /* render.pictures energy */
#define KICK_DIR_WALKER "walker"
#define KICK_DIR_PHASE "phase"
#define KICK_DIR_ANGLES "angles"
#define KICK_DIR_SLIDE "slide"
#define KICK_FILE_FRAME "frame_%05zu.png" /* printf format, frame number from 1 */

/* ---- the lesson level: OUT/<stem>/ (and the top: OUT/) ---- */
#define KICK_FILE_INDEX "index.html"
#define KICK_NAME_SLIDE_VIDEO "slide" /* the videos' name without extension (media/video.h) */
#define KICK_FILE_SLIDE_MP4 KICK_NAME_SLIDE_VIDEO ".mp4"
#define KICK_FILE_SLIDE_WEBM KICK_NAME_SLIDE_VIDEO ".webm"
#define KICK_FILE_SLIDE_GIF KICK_NAME_SLIDE_VIDEO ".gif"
#define KICK_DIR_SWEEP "sweep"
#define KICK_DIR_SWEEP_PREFIX "sweep-" /* sweep-NAME, sweep-shards, sweep-NAME-shards */
#define KICK_FILE_SWEEP_CSV "sweep.csv"
#define KICK_FILE_SWEEP_PNG "sweep.png"

/* A folder below OUT, as the list of names kick_outdir_begin takes. */
#define KICK_FOLDER_MAX_DEPTH 3
#define KICK_FOLDER_NAME_MAX 96 /* a run or sweep name (< 64) with a prefix or suffix */
struct kick_folder {
    const char *part[KICK_FOLDER_MAX_DEPTH]; /* names from OUT down, part[0] the stem */
    size_t n;                                /* how many of part[] are used */
    char name[2][KICK_FOLDER_NAME_MAX];      /* storage for the composed names */
};

/* OUT/<stem>/<run>/: a run's results (kick run, and fixpoint.csv). */
void kick_folder_run(struct kick_folder *f, const char *stem, const char *run);

/* OUT/<stem>/slide/: the lesson's runs side by side. */
void kick_folder_lesson_slide(struct kick_folder *f, const char *stem);

/* OUT/<stem>/sweep/ or OUT/<stem>/sweep-NAME/ (sweep "" is the plain [sweep]). */
void kick_folder_sweep(struct kick_folder *f, const char *stem, const char *sweep);

/* OUT/<stem>/sweep[-NAME]-shards/ (all shards) or, with k >= 1, its K-of-N/. */
void kick_folder_sweep_shard(struct kick_folder *f, const char *stem, const char *sweep, int k,
                             int n);

/* The name of shard K of N's folder ("K-of-N") and of its file
 * ("sweep-K-of-N.csv") into buf. */
void kick_path_shard_folder(char *buf, size_t len, int k, int n);
void kick_path_shard_file(char *buf, size_t len, int k, int n);

/* 1 when NAME is a shard folder's name "K-of-N", whole numbers with
 * 1 <= K <= N <= max_n (then *k, *n set); -1 when it is written so but
 * its numbers are outside that (a split kick never makes); 0 otherwise. */
int kick_path_parse_shard_folder(const char *name, int max_n, int *k, int *n);

/* 1 when a run called NAME would share its folder OUT/<stem>/NAME with an
 * entry of the lesson level (slide, sweep, sweep-*, index.html, ...); then
 * writes the reason (a sentence) into why. */
int kick_path_reserved_run_name(const char *name, char *why, size_t n);

/* 1 when a sweep called NAME ([sweep NAME]) would have its results
 * folder sweep-NAME/ where another sweep's shards go: `shards` (the plain
 * [sweep]'s sweep-shards/) or a name ending in `-shards` ([sweep X]'s
 * sweep-X-shards/); then writes the reason (a sentence) into why. */
int kick_path_reserved_sweep_name(const char *name, char *why, size_t n);

/* 1 when a lesson whose stem is STEM would collide with an entry of OUT
 * itself (index.html). */
int kick_path_reserved_lesson_stem(const char *stem, char *why, size_t n);

/* The names a run may not take, for documentation ("slide, slide.mp4, ...,
 * sweep-*"). */
const char *kick_path_reserved_names(void);

#endif
