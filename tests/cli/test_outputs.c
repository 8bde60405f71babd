/* test_outputs.c - issue 12 as a user meets it: every flag means what it
 * says (--set on every command, checked together; --no-frames lifts the
 * frame limit), no command writes into another's folder, a failed write
 * leaves nothing behind and says what was kept, and summary.txt says how a
 * run was made and whether the walk settled. */
#include <errno.h>
#include <math.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include "helpers.h"

/* ---- --set ---------------------------------------------------------------- */

/* phi1 and phi2 raised together are a valid start in either order: the
 * overrides are all applied before the settings are checked (issue 12's
 * example; phi1 alone above phi2 puts the swing foot below the floor). */
static void set_overrides_are_checked_together_in_any_order(void **state)
{
    (void)state;
    char *err = NULL;
    const char *l = "lessons/02-first-step.lesson";
    assert_int_equal(kick(NULL, &err, "check %s --set run.phi1=0.2367 --set run.phi2=0.2367", l),
                     0);
    free(err);
    assert_int_equal(kick(NULL, &err, "check %s --set run.phi2=0.2367 --set run.phi1=0.2367", l),
                     0);
    free(err);
    assert_int_equal(kick(NULL, &err, "run %s --no-frames --out '%s/set' --set run.phi1=0.2367 "
                                      "--set run.phi2=0.2367", l, tmp_root), 0);
    free(err);
    char path[600];
    snprintf(path, sizeof path, "%s/set/02-first-step/figure3/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nrun.phi1 = 0.2367\n"));
    assert_non_null(strstr(sum, "\nrun.phi2 = 0.2367\n"));
    free(sum);

    /* phi1 alone: refused at the run's line, naming the overrides */
    assert_int_equal(kick(NULL, &err, "check %s --set run.phi1=0.2367", l), 2);
    assert_non_null(strstr(err, "lessons/02-first-step.lesson:"));
    assert_non_null(strstr(err, "run `figure3` (with the --set overrides): the swing foot starts"));
    free(err);
    /* a bad override is reported once, before anything runs */
    assert_int_equal(kick(NULL, &err, "run %s --no-frames --out '%s/set2' --set model.hip_mas=1",
                          l, tmp_root), 2);
    assert_non_null(strstr(err, "--set model.hip_mas=1: unknown key `hip_mas` in [model]; "
                                "did you mean `hip_mass`?"));
    assert_null(strstr(strstr(err, "hip_mas=1") + 1, "hip_mas=1"));
    free(err);
    snprintf(path, sizeof path, "%s/set2", tmp_root);
    assert_int_equal(count_entries(path), 0);
    assert_int_equal(kick(NULL, &err, "check %s --set oops", l), 2);
    assert_non_null(strstr(err, "--set oops: write it as SECTION.KEY=VALUE"));
    free(err);
}

/* run, check, fixpoint and sweep all take --set, with the same effect. */
static void set_works_on_every_subcommand(void **state)
{
    (void)state;
    char *out = NULL, *err = NULL;
    const char *l = "lessons/02-first-step.lesson";
    /* a bad value is refused by every command alike */
    const char *cmds[] = {"check", "run --no-frames", "fixpoint", "sweep"};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        int st = kick(NULL, &err, "%s %s --out '%s/every' --set run.steps=0", cmds[i], l,
                      tmp_root);
        if (strcmp(cmds[i], "check") == 0) { /* check has no --out */
            free(err);
            st = kick(NULL, &err, "check %s --set run.steps=0", l);
        }
        if (st != 2)
            fail_msg("kick %s --set run.steps=0 exited %d, expected 2:\n%s", cmds[i], st, err);
        assert_non_null(strstr(err, "run.steps = 0 is out of range"));
        free(err);
    }
    /* and a good one changes what is computed: a sweep of one step per cell */
    assert_int_equal(kick(&out, &err, "sweep %s --out '%s/every' --jobs 2 --set run.steps=1 "
                                      "--set render.width=64 --set render.height=64",
                          l, tmp_root), 0);
    free(out);
    free(err);
    char path[600];
    snprintf(path, sizeof path, "%s/every/02-first-step/sweep/sweep.csv", tmp_root);
    char *csv = slurp(path);
    assert_non_null(csv);
    /* steps is the last column: no cell took more than the one step asked for */
    int rows = 0;
    for (char *line = strtok(csv, "\n"); line; line = strtok(NULL, "\n")) {
        const char *last = strrchr(line, ',');
        assert_non_null(last);
        if (rows++ == 0)
            assert_string_equal(last, ",steps");
        else
            assert_true(atoi(last + 1) <= 1);
    }
    assert_int_equal(rows, 1 + 41);
    free(csv);
    /* fixpoint searches from the overridden state: a start far from any gait fails */
    assert_int_equal(kick(&out, NULL, "fixpoint lessons/06-downhill.lesson --run gait --out "
                                      "'%s/every' --set run.dphi1=-0.01 --set run.dphi2=5", tmp_root),
                     1);
    free(out);
}

/* --set RUN.SECTION.KEY=VALUE changes the run called RUN only (issue 31's
 * lesson 5 example: legs = stance is good for its pulse run `gait` and bad
 * for its sine run); a run name may hold dots (the run is what comes before
 * the last two); a name that is no run of the lesson is refused, with the
 * runs it has. */
static void set_can_name_one_run(void **state)
{
    (void)state;
    char *err = NULL, path[600];
    assert_int_equal(kick(NULL, &err, "run lessons/03-heel-strike.lesson --no-frames --out "
                                      "'%s/one' --set plastic.impact.restitution=0.25", tmp_root),
                     0);
    free(err);
    static const char *const runs[] = {"plastic", "figure4", "elastic"};
    static const char *const eta[] = {"0.25", "0.5", "1"};
    for (int k = 0; k < 3; k++) {
        snprintf(path, sizeof path, "%s/one/03-heel-strike/%s/summary.txt", tmp_root, runs[k]);
        char *sum = slurp(path), want[64];
        assert_non_null(sum);
        snprintf(want, sizeof want, "\nimpact.restitution = %s\n", eta[k]);
        if (!strstr(sum, want))
            fail_msg("%s: no `%s`", path, want + 1);
        free(sum);
    }
    const char *l5 = "lessons/05-when-and-where.lesson";
    assert_int_equal(kick(NULL, &err, "check %s --set gait.actuation.legs=stance", l5), 0);
    free(err);
    assert_int_equal(kick(NULL, &err, "check %s --set actuation.legs=stance", l5), 2);
    assert_non_null(strstr(err, "run `sine` (with the --set overrides)"));
    free(err);
    assert_int_equal(kick(NULL, &err, "check %s --set gaits.actuation.legs=stance", l5), 2);
    assert_non_null(strstr(err, "--set gaits.actuation.legs=stance: the lesson has no run "
                                "`gaits` (did you mean `gait`?): its runs are `gait`, `sine`"));
    free(err);
    assert_int_equal(kick(NULL, &err, "check %s --set .actuation.legs=stance", l5), 2);
    assert_non_null(strstr(err, "RUN.SECTION.KEY=VALUE for the run called RUN"));
    free(err);
    char lesson[600];
    lesson_file(lesson, sizeof lesson, "dotted", QUICK_WALKER QUICK_RUN("a.b") QUICK_RUN("c"));
    assert_int_equal(kick(NULL, &err, "run '%s' --no-frames --out '%s/dots' --set "
                                      "a.b.model.slope=0.0095", lesson, tmp_root), 0);
    free(err);
    snprintf(path, sizeof path, "%s/dots/dotted/a.b/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nmodel.slope = 0.0095\n"));
    free(sum);
    snprintf(path, sizeof path, "%s/dots/dotted/c/summary.txt", tmp_root);
    sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nmodel.slope = 0.009\n"));
    free(sum);
}

/* --no-frames and render.pictures = none (also through --set) lift the
 * frame-count limit, which only pictures need; check sees it as run would. */
static void frame_limit_applies_only_when_pictures_are_drawn(void **state)
{
    (void)state;
    char lesson[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "long",
                "[run r]\nsteps = 1\nduration = 4000\nsolver.max_time = 5000\n");
    assert_int_equal(kick(NULL, &err, "check '%s'", lesson), 2);
    assert_non_null(strstr(err, ":1: run `r`: duration 4000 s x fps 30 x slowdown 1 is 120000 "
                                "frames; the limit is 100000"));
    free(err);
    assert_int_equal(kick(NULL, NULL, "check '%s' --no-frames", lesson), 0);
    assert_int_equal(kick(NULL, NULL, "check '%s' --set render.pictures=none", lesson), 0);
    assert_int_equal(kick(NULL, NULL, "run '%s' --no-frames --out '%s/long'", lesson, tmp_root),
                     0);
    assert_int_equal(kick(NULL, NULL, "run '%s' --set render.pictures=none --out '%s/long'",
                          lesson, tmp_root), 0);
    char path[700];
    snprintf(path, sizeof path, "%s/long/long/r/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nrender.pictures = none\n"));
    free(sum);
    /* drawing them is still refused */
    assert_int_equal(kick(NULL, &err, "run '%s' --out '%s/long2'", lesson, tmp_root), 2);
    assert_non_null(strstr(err, "120000 frames"));
    free(err);
}

/* ---- names and folders ---------------------------------------------------- */

/* A run named like a lesson-level output is refused at its line by check
 * and by every command, and nothing is written. */
static void reserved_run_names_are_refused_at_their_line(void **state)
{
    (void)state;
    const char *names[] = {"slide", "sweep", "sweep-shards", "sweep-delay", "index.html",
                           "slide.mp4", "slide.webm", "slide.gif", "poster.png"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char lesson[600], text[200], *err = NULL, want[800], out[600];
        snprintf(text, sizeof text, "[run ok]\nsteps = 1\n[run %s]\nsteps = 1\n", names[i]);
        lesson_file(lesson, sizeof lesson, "names", text);
        assert_int_equal(kick(NULL, &err, "check '%s'", lesson), 2);
        snprintf(want, sizeof want, "%s:3: a run cannot be called `%s`: ", lesson, names[i]);
        if (!strstr(err, want))
            fail_msg("no `%s` in:\n%s", want, err);
        assert_non_null(strstr(err, "rename the run"));
        free(err);
        snprintf(out, sizeof out, "%s/names-out", tmp_root);
        assert_int_equal(kick(NULL, NULL, "run '%s' --no-frames --out '%s'", lesson, out), 2);
        assert_int_equal(kick(NULL, NULL, "fixpoint '%s' --out '%s'", lesson, out), 2);
        assert_int_equal(count_entries(out), 0);
    }
    /* names that only look alike are fine */
    char lesson[600];
    lesson_file(lesson, sizeof lesson, "names", "[run slides]\nsteps = 1\n[run my-sweep]\n"
                                                "steps = 1\n[run index]\nsteps = 1\n");
    assert_int_equal(kick(NULL, NULL, "check '%s'", lesson), 0);
    /* and a lesson cannot be called like OUT's own page */
    char page[600], *err = NULL;
    lesson_file(page, sizeof page, "index.html", "[run r]\nsteps = 1\n");
    assert_int_equal(kick(NULL, &err, "check '%s'", page), 2);
    assert_non_null(strstr(err, "OUT/index.html"));
    free(err);
}

/* Every file below ROOT as "path inode size mtime\n" lines, sorted. */
static char *tree(const char *root)
{
    char *out = NULL;
    sh(&out, NULL, "cd '%s' && find . -type f -printf '%%p %%i %%s %%T@\\n' | sort", root);
    assert_non_null(out);
    return out;
}

/* The lines of A whose path starts with PREFIX (a folder, "./x/y/"). */
static char *lines_under(const char *a, const char *prefix)
{
    char *r = calloc(1, strlen(a) + 1);
    for (const char *l = a; *l;) {
        const char *nl = strchr(l, '\n');
        size_t n = nl ? (size_t)(nl - l + 1) : strlen(l);
        if (!strncmp(l, prefix, strlen(prefix)))
            strncat(r, l, n);
        l += n;
    }
    return r;
}

/* The lines of A and B under PREFIX are the same. */
static void same_under(const char *a, const char *b, const char *prefix)
{
    char *la = lines_under(a, prefix), *lb = lines_under(b, prefix);
    assert_non_null(la);
    assert_non_null(lb);
    const int same = !strcmp(la, lb);
    if (!same)
        print_error("under %s:\n%s\nbecame\n%s\n", prefix, la, lb);
    free(la);
    free(lb);
    assert_true(same);
}

/* run, fixpoint, sweep (whole and sharded) each write only their own
 * folder: what one wrote is, file for file (inode, size, time), still
 * there after the others, except the fixpoint.csv that fixpoint adds to a
 * run's folder (which run then keeps). */
static void no_subcommand_writes_into_another_s_folder(void **state)
{
    (void)state;
    char lesson[600], out[600];
    lesson_file(lesson, sizeof lesson, "folders",
                "[render]\nwidth = 64\nheight = 64\npictures = slide poster\nfps = 10\n"
                QUICK_WALKER
                QUICK_RUN("a")
                QUICK_RUN("b")
                "[sweep]\nx = run.dphi1 -0.22 -0.2 2\nrun = a\nmeasure = steps\n"
                "[sweep two]\nx = run.dphi1 -0.22 -0.2 3\nrun = b\nmeasure = steps\n");
    snprintf(out, sizeof out, "%s/folders-out", tmp_root);
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    char *after_run = tree(out);
    assert_non_null(strstr(after_run, "./folders/a/summary.txt "));
    assert_non_null(strstr(after_run, "./folders/a/poster.png "));
    assert_non_null(strstr(after_run, "./folders/slide/frame_00001.png "));

    assert_int_equal(kick(NULL, NULL, "fixpoint '%s' --run a --out '%s'", lesson, out), 0);
    char *after_fix = tree(out);
    /* a's files are the same files (hard links), only fixpoint.csv is new */
    char *run_a = lines_under(after_run, "./folders/a/");
    char *fix_a = lines_under(after_fix, "./folders/a/");
    for (char *l = run_a; *l; l = strchr(l, '\n') + 1) {
        char line[400];
        snprintf(line, sizeof line, "%.*s", (int)(strchr(l, '\n') - l + 1), l);
        if (!strstr(fix_a, line))
            fail_msg("fixpoint changed run a's file: %s", line);
    }
    same_under(after_run, after_fix, "./folders/b/");
    same_under(after_run, after_fix, "./folders/slide/");

    assert_int_equal(kick(NULL, NULL, "sweep '%s' --jobs 2 --out '%s'", lesson, out), 0);
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --sweep two --shard 1/2 --out '%s'", lesson,
                          out), 0);
    char *after_sweep = tree(out);
    /* the sweeps added their own folders and changed nothing of the runs' */
    same_under(after_fix, after_sweep, "./folders/a/");
    same_under(after_fix, after_sweep, "./folders/b/");
    same_under(after_fix, after_sweep, "./folders/slide/");
    assert_non_null(strstr(after_sweep, "./folders/sweep/sweep.csv "));
    assert_non_null(strstr(after_sweep, "./folders/sweep-two-shards/1-of-2/sweep-1-of-2.csv "));

    /* running again replaces the runs' and slide's files, not the sweeps' */
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    char *again = tree(out);
    same_under(after_sweep, again, "./folders/sweep");
    /* and keeps fixpoint's file as it was */
    char *fix_csv = lines_under(after_sweep, "./folders/a/fixpoint.csv");
    assert_true(strlen(fix_csv) > 0);
    assert_non_null(strstr(again, fix_csv));
    free(fix_csv);
    free(run_a);
    free(fix_a);
    free(after_run);
    free(after_fix);
    free(after_sweep);
    free(again);
}

/* The lesson's side-by-side shows its runs as they were when it was drawn:
 * a run replaced without drawing it again (--run NAME, --no-frames) takes
 * it away, with a line that says so, and the page no longer shows it; a run
 * that draws no pictures (and so is not on it) leaves it; and a symbolic
 * link in its place is removed, not followed. */
static void stale_side_by_side_is_removed(void **state)
{
    (void)state;
#if KICK_HAVE_RENDER
    char lesson[600], out[600], page[700], outside[600];
    lesson_file(lesson, sizeof lesson, "stale",
                QUICK_SLIDES QUICK_WALKER
                QUICK_RUN("a")
                QUICK_RUN("b")
                QUICK_RUN("quiet") "render.pictures = none\n");
    snprintf(out, sizeof out, "%s/stale-out", tmp_root);
    snprintf(page, sizeof page, "%s/stale/index.html", out);
    const char *removed = KICK_HAVE_VIDEO ? "stale: removed slide/, slide.mp4, the runs side by side"
                                          : "stale: removed slide/, the runs side by side";
    char *o = NULL, *text = NULL, *t = NULL;

    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    t = tree(out);
    assert_non_null(strstr(t, "./stale/slide/frame_00001.png "));
    assert_true(!KICK_HAVE_VIDEO || strstr(t, "./stale/slide.mp4 "));
    free(t);
    text = slurp(page);
    assert_non_null(strstr(text, "All runs side by side"));
    free(text);

    /* a run that is not on the side-by-side: it stays, file for file */
    char *before = tree(out);
    assert_int_equal(kick(&o, NULL, "run '%s' --run quiet --out '%s'", lesson, out), 0);
    assert_null(strstr(o, "removed"));
    free(o);
    char *after = tree(out);
    same_under(before, after, "./stale/slide");
    free(before);
    free(after);

    /* one of its runs alone: the side-by-side goes, and the page says no more of it */
    assert_int_equal(kick(&o, NULL, "run '%s' --run a --out '%s'", lesson, out), 0);
    if (!strstr(o, removed))
        fail_msg("no `%s` in:\n%s", removed, o);
    assert_non_null(strstr(o, "draws them again"));
    free(o);
    t = tree(out);
    assert_null(strstr(t, "./stale/slide/"));
    assert_null(strstr(t, "./stale/slide.mp4 "));
    assert_non_null(strstr(t, "./stale/b/poster.png ")); /* the other run's pictures stay */
    free(t);
    text = slurp(page);
    assert_null(strstr(text, "All runs side by side"));
    free(text);

    /* --no-frames: the runs lose their pictures, and so do the side-by-side and the page */
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    assert_int_equal(kick(&o, NULL, "run '%s' --no-frames --out '%s'", lesson, out), 0);
    assert_non_null(strstr(o, removed));
    free(o);
    t = tree(out);
    assert_null(strstr(t, "./stale/slide/"));
    assert_null(strstr(t, "./stale/a/poster.png "));
    free(t);
    text = slurp(page);
    assert_null(strstr(text, "All runs side by side"));
    assert_null(strstr(text, "a/poster.png"));
    free(text);

    /* a link planted where the side-by-side was: removed, what it points to untouched */
    snprintf(outside, sizeof outside, "%s/stale-outside", tmp_root);
    assert_int_equal(sh(NULL, NULL, "mkdir -p '%s' && echo keep > '%s/frame_00001.png' && "
                                    "ln -s '%s' '%s/stale/slide'",
                        outside, outside, outside, out), 0);
    assert_int_equal(kick(NULL, NULL, "run '%s' --run a --out '%s'", lesson, out), 0);
    assert_int_equal(sh(NULL, NULL, "test ! -e '%s/stale/slide' && test ! -L '%s/stale/slide' "
                                    "&& grep -q keep '%s/frame_00001.png'",
                        out, out, outside), 0);
#else
    skip();
#endif
}

/* The inode of OUT/FILE, or 0 when there is none. */
static ino_t inode_of(const char *out, const char *file)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", out, file);
    struct stat st;
    return stat(path, &st) == 0 ? st.st_ino : 0;
}

/* With one run drawn (the other draws no pictures) the side-by-side is that
 * run's slide: its frames and video are the run's files, hard-linked, not
 * drawn and encoded again; a second `kick run` links the new ones. */
static void one_run_side_by_side_links_the_run_s_files(void **state)
{
    (void)state;
#if KICK_HAVE_RENDER
    char lesson[600], out[600];
    lesson_file(lesson, sizeof lesson, "single",
                QUICK_SLIDES QUICK_WALKER
                QUICK_RUN("a")
                QUICK_RUN("quiet") "render.pictures = none\n");
    snprintf(out, sizeof out, "%s/single-out", tmp_root);
    for (int round = 0; round < 2; round++) {
        assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
        int frames = 0;
        for (int k = 1;; k++, frames++) {
            char own[100], side[100];
            snprintf(own, sizeof own, "single/a/slide/frame_%05d.png", k);
            snprintf(side, sizeof side, "single/slide/frame_%05d.png", k);
            const ino_t a = inode_of(out, own), b = inode_of(out, side);
            if (!a && !b)
                break;
            if (a != b)
                fail_msg("round %d: %s is inode %lu, %s is %lu", round, side,
                         (unsigned long)b, own, (unsigned long)a);
        }
        assert_true(frames > 10);
        const ino_t a = inode_of(out, "single/a/slide.mp4");
        assert_true(a == inode_of(out, "single/slide.mp4"));
        assert_true(!KICK_HAVE_VIDEO || a != 0);
        char *t = tree(out);
        assert_null(strstr(t, "/.")); /* no temporary name left */
        free(t);
    }
#else
    skip();
#endif
}

/* The side-by-side draws the pictures of the lesson's [render] pictures,
 * whatever its runs ask for their own: runs that write only their poster
 * are still on it, frame for frame the same as where the runs draw their own
 * slides too, and it is drawn, not linked, where the one run on it has no
 * slide of its own. */
static void runs_with_only_a_poster_are_side_by_side(void **state)
{
    (void)state;
#if KICK_HAVE_RENDER
    char full[600], posters[600], single[600], out[600];
    lesson_file(full, sizeof full, "full",
                "[lesson]\ntitle = Same\n" QUICK_SLIDES QUICK_WALKER QUICK_RUN("a") QUICK_RUN("b"));
    lesson_file(posters, sizeof posters, "posters",
                "[lesson]\ntitle = Same\n" QUICK_SLIDES QUICK_WALKER
                QUICK_RUN("a") "render.pictures = poster\n"
                QUICK_RUN("b") "render.pictures = poster\n");
    lesson_file(single, sizeof single, "one-poster",
                QUICK_SLIDES QUICK_WALKER QUICK_RUN("a") "render.pictures = poster\n"
                QUICK_RUN("quiet") "render.pictures = none\n");
    snprintf(out, sizeof out, "%s/posters-out", tmp_root);
    assert_int_equal(kick(NULL, NULL, "run '%s' '%s' '%s' --out '%s'", full, posters, single,
                          out), 0);
    char *t = tree(out);
    assert_non_null(strstr(t, "./full/a/slide/frame_00001.png "));
    assert_non_null(strstr(t, "./posters/a/poster.png "));
    assert_non_null(strstr(t, "./posters/b/poster.png "));
    assert_null(strstr(t, "./posters/a/slide"));
    assert_null(strstr(t, "./posters/b/slide"));
    assert_non_null(strstr(t, "./posters/slide/frame_00001.png "));
    assert_true(!KICK_HAVE_VIDEO || strstr(t, "./posters/slide.mp4 "));
    assert_null(strstr(t, "./one-poster/a/slide"));
    assert_non_null(strstr(t, "./one-poster/slide/frame_00001.png "));
    assert_true(!KICK_HAVE_VIDEO || strstr(t, "./one-poster/slide.mp4 "));
    free(t);
    int frames = 0;
    for (int k = 1;; k++, frames++) {
        char a[1200], b[1200];
        snprintf(a, sizeof a, "%s/full/slide/frame_%05d.png", out, k);
        snprintf(b, sizeof b, "%s/posters/slide/frame_%05d.png", out, k);
        const int ea = access(a, F_OK) == 0, eb = access(b, F_OK) == 0;
        if (ea != eb)
            fail_msg("frame %d is in only one of full/slide/ and posters/slide/", k);
        if (!ea)
            break;
        if (sh(NULL, NULL, "cmp -s '%s' '%s'", a, b) != 0)
            fail_msg("%s and %s differ", a, b);
    }
    assert_true(frames > 10);
    char page[700];
    snprintf(page, sizeof page, "%s/posters/index.html", out);
    char *text = slurp(page);
    assert_non_null(strstr(text, "All runs side by side"));
    assert_null(strstr(text, "Run a: slide"));
    free(text);
#else
    skip();
#endif
}

/* A run that draws ends by saying where to look: OUT/index.html, and the
 * lesson's own page when one lesson ran, both of which are there; a run
 * that leaves no page (--no-frames, or no run draws) says nothing of one. */
static void a_run_that_draws_says_where_to_look(void **state)
{
    (void)state;
#if KICK_HAVE_RENDER
    char lesson[600], other[600], quiet[600], out[600], want[2000], path[700];
    lesson_file(lesson, sizeof lesson, "look", QUICK_SLIDES QUICK_WALKER QUICK_RUN("a"));
    lesson_file(other, sizeof other, "look-too", QUICK_SLIDES QUICK_WALKER QUICK_RUN("a"));
    lesson_file(quiet, sizeof quiet, "quiet-look",
                QUICK_WALKER QUICK_RUN("a") "render.pictures = none\n");
    snprintf(out, sizeof out, "%s/look-out", tmp_root);
    char *o = NULL;

    assert_int_equal(kick(&o, NULL, "run '%s' --out '%s'", lesson, out), 0);
    snprintf(want, sizeof want, "\nopen %s/index.html in a browser: every lesson's page "
                                "(this one: %s/look/index.html)\n", out, out);
    const size_t lw = strlen(want), lo = strlen(o);
    if (lo < lw || strcmp(o + lo - lw, want))
        fail_msg("stdout does not end with `%s`:\n%s", want + 1, o);
    free(o);
    snprintf(path, sizeof path, "%s/index.html", out);
    assert_int_equal(access(path, F_OK), 0);
    snprintf(path, sizeof path, "%s/look/index.html", out);
    assert_int_equal(access(path, F_OK), 0);

    /* two lessons: the index alone (it lists both) */
    assert_int_equal(kick(&o, NULL, "run '%s' '%s' --out '%s'", lesson, other, out), 0);
    snprintf(want, sizeof want, "\nopen %s/index.html in a browser: every lesson's page\n", out);
    if (!strstr(o, want))
        fail_msg("no `%s` in:\n%s", want + 1, o);
    free(o);

    assert_int_equal(kick(&o, NULL, "run '%s' --no-frames --out '%s'", lesson, out), 0);
    assert_null(strstr(o, "in a browser"));
    free(o);
    snprintf(out, sizeof out, "%s/quiet-look-out", tmp_root);
    assert_int_equal(kick(&o, NULL, "run '%s' --out '%s'", quiet, out), 0);
    assert_null(strstr(o, "in a browser"));
    free(o);
#else
    skip();
#endif
}

/* ---- failed writes ---------------------------------------------------------- */

/* Asserts what a failed write leaves: exit 1, no success line on stdout, the
 * reason and what was kept on stderr, no temporary folder below OUT. */
static void assert_clean_failure(int st, const char *out, const char *err, const char *reason,
                                 const char *outdir)
{
    if (st != 1)
        fail_msg("exit %d, expected 1; stderr:\n%s", st, err);
    if (strstr(out, "->"))
        fail_msg("a success line after a failed write:\n%s", out);
    if (!strstr(err, reason))
        fail_msg("no reason `%s` in:\n%s", reason, err);
    if (!strstr(err, "was kept as it was") && !strstr(err, "nothing was written to")
        && !strstr(err, "was replaced: "))
        fail_msg("stderr does not say what was kept:\n%s", err);
    char *left = NULL;
    sh(&left, NULL, "find '%s' -name '.*tmp*' 2>/dev/null", outdir);
    assert_string_equal(left, "");
    free(left);
}

static void out_naming_a_file_fails_without_a_success_line(void **state)
{
    (void)state;
    char file[600], *out = NULL, *err = NULL;
    snprintf(file, sizeof file, "%s/a-file", tmp_root);
    write_file(file, "not a folder\n");
    const char *cmds[] = {"run lessons/02-first-step.lesson --no-frames",
                          "fixpoint lessons/06-downhill.lesson --run gait",
                          "sweep lessons/02-first-step.lesson --set run.steps=1 --jobs 2"};
    for (size_t i = 0; i < 3; i++) {
        int st = kick(&out, &err, "%s --out '%s'", cmds[i], file);
        assert_clean_failure(st, out, err, "Not a directory", tmp_root);
        assert_non_null(strstr(err, "nothing was written to"));
        free(out);
        free(err);
    }
    char *text = slurp(file);
    assert_string_equal(text, "not a folder\n");
    free(text);
}

/* A file over `ulimit -f` (a disk that fills up): the run exits 1 with the
 * reason, prints no success line, and the earlier output stays byte for
 * byte; the same with no earlier output leaves no folder at all. The limit
 * (sh's ulimit counts 512-byte blocks: 16 KiB) lets steps.csv (8.4 KB for
 * 30 strikes) through and stops trajectory.csv (55 KB). */
static void full_disk_fails_cleanly_and_keeps_the_previous_output(void **state)
{
    (void)state;
    char outdir[600], *out = NULL, *err = NULL;
    snprintf(outdir, sizeof outdir, "%s/full", tmp_root);
    const char *l = "tests/cli/hip-heavy.lesson --no-frames";
    /* nothing earlier: nothing is left, not even the lesson's folder */
    int st = sh(&out, &err, "ulimit -f 32; '%s' run %s --out '%s'", kick_bin, l, outdir);
    assert_clean_failure(st, out, err, "cannot write trajectory.csv: File too large", tmp_root);
    free(out);
    free(err);
    assert_int_equal(access(outdir, F_OK), -1);

    assert_int_equal(kick(NULL, NULL, "run %s --out '%s'", l, outdir), 0);
    char steps[700];
    snprintf(steps, sizeof steps, "%s/hip-heavy/hip_heavy/trajectory.csv", outdir);
    char *before = slurp(steps);
    assert_non_null(before);
    st = sh(&out, &err, "ulimit -f 32; '%s' run %s --set run.steps=20 --out '%s'", kick_bin, l,
            outdir);
    assert_clean_failure(st, out, err, "File too large", outdir);
    char want[800];
    snprintf(want, sizeof want, "nothing in %s/hip-heavy/ was replaced: hip_heavy/ is as it was",
             outdir);
    assert_non_null(strstr(err, want));
    free(out);
    free(err);
    char *after = slurp(steps);
    assert_string_equal(after, before);
    free(before);
    free(after);

    /* a real full file system, where this process may mount one */
    char mnt[600];
    snprintf(mnt, sizeof mnt, "%s/tiny", tmp_root);
    mkdir(mnt, 0777);
    if (mount("kick-test", mnt, "tmpfs", 0, "size=64k") != 0) {
        printf("  (no tmpfs: %s; the ulimit case stands for a full disk)\n", strerror(errno));
        return;
    }
    st = kick(&out, &err, "run %s --out '%s/o'", l, mnt);
    assert_clean_failure(st, out, err, "No space left on device", mnt);
    free(out);
    free(err);
    char o[700];
    snprintf(o, sizeof o, "%s/o", mnt);
    assert_int_equal(access(o, F_OK), -1);
    umount(mnt);
}

/* A folder kick may not write into: exit 1, the reason, nothing written. */
static void read_only_folder_fails_cleanly(void **state)
{
    (void)state;
    char ro[600], *out = NULL, *err = NULL;
    snprintf(ro, sizeof ro, "%s/ro", tmp_root);
    mkdir(ro, 0777);
    int mounted = 0;
    if (geteuid() == 0) {
        /* root writes through permissions: a read-only mount is needed */
        if (mount("kick-test", ro, "tmpfs", MS_RDONLY, "size=64k") != 0) {
            printf("  (root without mount: %s; skipped)\n", strerror(errno));
            skip();
        }
        mounted = 1;
    } else {
        chmod(ro, 0555);
    }
    int st = kick(&out, &err, "run lessons/02-first-step.lesson --no-frames --out '%s'", ro);
    assert_clean_failure(st, out, err, mounted ? "Read-only file system" : "Permission denied",
                         tmp_root);
    assert_int_equal(count_entries(ro), 0);
    free(out);
    free(err);
    if (mounted)
        umount(ro);
    else
        chmod(ro, 0777);
}

/* ---- summary.txt ---------------------------------------------------------- */

/* summary.txt records kick's version, the lesson's path and SHA-256 (as
 * sha256sum computes it) and every setting of the run, defaults included,
 * as the lesson gave them (hip_heavy has start = fixpoint: its state is the
 * search's starting guess); the settings alone, given back as --set, make
 * the same steps.csv. */
static void summary_says_how_the_run_was_made(void **state)
{
    (void)state;
    char outdir[600], path[800], *sum = NULL, *keys = NULL, *sha = NULL;
    snprintf(outdir, sizeof outdir, "%s/how", tmp_root);
    const char *l = "tests/cli/hip-heavy.lesson";
    assert_int_equal(kick(NULL, NULL, "run %s --run hip_heavy --no-frames --out '%s' --set "
                                      "render.width=640", l, outdir), 0);
    snprintf(path, sizeof path, "%s/hip-heavy/hip_heavy/summary.txt", outdir);
    sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nkick_version = " KICK_VERSION "\n"));
    assert_non_null(strstr(sum, "lesson = tests/cli/hip-heavy.lesson\n"));
    assert_int_equal(sh(&sha, NULL, "sha256sum %s | cut -c1-64", l), 0);
    char want[200];
    snprintf(want, sizeof want, "\nlesson_sha256 = %.64s\n", sha);
    assert_non_null(strstr(sum, want));
    free(sha);
    /* the override, a lesson value and a default */
    assert_non_null(strstr(sum, "\nrender.width = 640\n"));
    assert_non_null(strstr(sum, "\nmodel.hip_mass = 1\n"));
    assert_non_null(strstr(sum, "\nactuation.profile = pulse\n"));
    assert_non_null(strstr(sum, "\nsolver.max_steps = 500000\n"));
    assert_non_null(strstr(sum, "\nsolver.max_time = 600\n"));
    assert_non_null(strstr(sum, "\nrun.start = fixpoint\n"));
    assert_non_null(strstr(sum, "\nrun.phi1 = 0.0385\n"));
    /* every setting of a run that `kick keys` lists */
    assert_int_equal(kick(&keys, NULL, "keys"), 0);
    int settings = 0;
    for (char *k = keys; k && *k; k = strchr(k, '\n') ? strchr(k, '\n') + 1 : NULL) {
        char name[80];
        if (sscanf(k, "%79[a-z0-9_.] (", name) != 1 || !strncmp(name, "lesson.", 7)
            || !strncmp(name, "sweep.", 6))
            continue;
        char line[100];
        snprintf(line, sizeof line, "\n%s = ", name);
        if (!strstr(sum, line))
            fail_msg("summary.txt has no `%s`", name);
        settings++;
    }
    assert_true(settings >= 34); /* 34 when this was written */
    free(keys);

    /* given back as --set on a lesson of defaults, the settings make the same run */
    char args[8000] = "", lesson[600];
    size_t len = 0;
    for (char *p = strstr(sum, "\nmodel."); p && *p; p = strchr(p + 1, '\n')) {
        char k[80], v[200];
        if (sscanf(p + 1, "%79[a-z0-9_.] = %199[^\n]", k, v) == 2 && strchr(k, '.'))
            len += (size_t)snprintf(args + len, sizeof args - len, " --set '%s=%s'", k, v);
    }
    lesson_file(lesson, sizeof lesson, "again", "[run hip_heavy]\n");
    char *err = NULL;
    if (sh(NULL, &err, "'%s' run '%s' --no-frames --out '%s'%s", kick_bin, lesson, outdir, args))
        fail_msg("the run from summary.txt's settings failed:\n%s", err);
    free(err);
    char a[800], b[800];
    snprintf(a, sizeof a, "%s/hip-heavy/hip_heavy/steps.csv", outdir);
    snprintf(b, sizeof b, "%s/again/hip_heavy/steps.csv", outdir);
    char *sa = slurp(a), *sb = slurp(b);
    assert_non_null(sa);
    assert_non_null(sb);
    assert_string_equal(sa, sb);
    free(sa);
    free(sb);
    free(sum);
}

/* Lesson 4's hip-heavy gait (as issue 12 found it, tests/cli/hip-heavy.lesson)
 * settles; with the kick at 0.3 s and started from the initial state it
 * walks its 30 steps while dying (it falls after 34), and summary.txt says
 * it has not settled. */
static void summary_says_whether_the_walk_settled(void **state)
{
    (void)state;
    char outdir[600], path[800];
    snprintf(outdir, sizeof outdir, "%s/settle", tmp_root);
    const char *l = "tests/cli/hip-heavy.lesson --no-frames";
    assert_int_equal(kick(NULL, NULL, "run %s --out '%s'", l, outdir), 0);
    snprintf(path, sizeof path, "%s/hip-heavy/hip_heavy/summary.txt", outdir);
    char *sum = slurp(path);
    assert_non_null(strstr(sum, "\noutcome = walking\n"));
    assert_non_null(strstr(sum, "\nsettled = yes\n"));
    assert_non_null(strstr(sum, "\nsettled_changes = 10\n"));
    free(sum);
    assert_int_equal(kick(NULL, NULL, "run %s --out '%s' --set actuation.delay=0.3 --set "
                                      "run.start=initial", l, outdir), 0);
    sum = slurp(path);
    assert_non_null(strstr(sum, "\nsteps = 30\n"));
    assert_non_null(strstr(sum, "\noutcome = walking\n"));
    assert_non_null(strstr(sum, "\nsettled = no\n"));
    assert_non_null(strstr(sum, "\nsettled_why = still changing\n"));
    double change = 0;
    const char *c = strstr(sum, "\nsettled_max_change = ");
    assert_non_null(c);
    assert_int_equal(sscanf(c, "\nsettled_max_change = %lf", &change), 1);
    assert_true(change > 1e-3); /* steps still shrinking by millimetres */
    free(sum);
}

/* A sweep can measure it: over the kick's delay from the initial state,
 * both cells walk their 30 steps but only the 0.6 s kick settles. */
static void sweeps_measure_whether_the_walk_settled(void **state)
{
    (void)state;
    char src[600], lesson[600], path[800];
    snprintf(src, sizeof src, "%s/tests/cli/hip-heavy.lesson", src_root);
    char *text = slurp(src);
    assert_non_null(text);
    char *with = malloc(strlen(text) + 200);
    if (!with)
        abort(); /* for gcc -O2: cmocka's asserts are not noreturn */
    sprintf(with, "%s[sweep]\nx = actuation.delay 0.3 0.6 2\nstart = initial\n"
                  "measure = settled steps\n", text);
    lesson_file(lesson, sizeof lesson, "settle-sweep", with);
    free(with);
    free(text);
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --jobs 2 --out '%s/ss'", lesson, tmp_root), 0);
    snprintf(path, sizeof path, "%s/ss/settle-sweep/sweep/sweep.csv", tmp_root);
    char *csv = slurp(path);
    assert_non_null(csv);
    assert_string_equal(csv, "actuation.delay,settled,steps\n0.3,0,30\n0.6,1,30\n");
    free(csv);
}

/* The value of KEY in summary.txt's text SUM (NaN when missing). */
static double summary_value(const char *sum, const char *key)
{
    char k[100];
    snprintf(k, sizeof k, "\n%s = ", key);
    const char *at = strstr(sum, k);
    return at ? strtod(at + strlen(k), NULL) : NAN;
}

/* A sweep measures the swing foot's lowest point as each cell's own run
 * records it (issue 31): lesson 4's pushed_off with its swing leg shortened
 * by 2, 4 and 6 cm, each cell equal to kick run's summary.txt with that
 * amplitude (summary.txt has 9 digits). */
static void sweeps_measure_the_swing_foot_s_lowest_point(void **state)
{
    (void)state;
    char src[600], lesson[600], path[800];
    snprintf(src, sizeof src, "%s/lessons/04-actuated-gait.lesson", src_root);
    char *text = slurp(src);
    assert_non_null(text);
    char *with = malloc(strlen(text) + 200);
    if (!with)
        abort(); /* for gcc -O2: cmocka's asserts are not noreturn */
    sprintf(with, "%s[sweep]\nrun = pushed_off\nx = actuation.amplitude -0.06 -0.02 3\n"
                  "start = initial\nmeasure = foot_clearance_min steps\n", text);
    lesson_file(lesson, sizeof lesson, "clearance", with);
    free(with);
    free(text);
    const char *few = "--set run.steps=3 --set run.start=initial";
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --jobs 2 --out '%s/fc' %s", lesson, tmp_root,
                          few), 0);
    snprintf(path, sizeof path, "%s/fc/clearance/sweep/sweep.csv", tmp_root);
    char *csv = slurp(path);
    assert_non_null(csv);
    assert_non_null(strstr(csv, "actuation.amplitude,foot_clearance_min,steps\n"));
    const char *row = strchr(csv, '\n') + 1;
    for (int i = 0; i < 3; i++, row = strchr(row, '\n') + 1) {
        double a, fc;
        assert_int_equal(sscanf(row, "%lf,%lf", &a, &fc), 2);
        assert_int_equal(kick(NULL, NULL, "run '%s' --run pushed_off --no-frames --out '%s/fr' "
                                          "%s --set actuation.amplitude=%.17g",
                              lesson, tmp_root, few, a), 0);
        snprintf(path, sizeof path, "%s/fr/clearance/pushed_off/summary.txt", tmp_root);
        char *sum = slurp(path);
        assert_non_null(sum);
        const double want = summary_value(sum, "foot_clearance_min");
        print_message("amplitude %g m: foot_clearance_min %.9g m (summary %.9g)\n", a, fc, want);
        assert_true(fabs(fc - want) <= 1e-8 * fabs(want));
        assert_true(fc > 0.0 && fc < 0.1); /* clear of the floor by a few cm */
        free(sum);
    }
    free(csv);
}

/* issue 34: the frame clock (render.fps, render.slowdown) chooses the
 * instants trajectory.csv shows, and nothing else: steps.csv is the same
 * byte for byte at 30 and at 7 frames a second, and with either method
 * (the samples come from the integrator's interpolant over the steps it
 * takes anyway; before, each sample stopped the integrator and its root
 * search, and the strikes moved in their last digits with the clock). */
static void the_frame_clock_changes_no_strike(void **state)
{
    (void)state;
    char lesson[512];
    lesson_file(lesson, sizeof lesson, "clock", QUICK_WALKER "[solver]\nrtol = 1e-10\n"
                "atol = 1e-10\n[run walk]\nsteps = 12\nduration = 60\nphi1 = 0.2\n"
                "dphi1 = -0.2\nphi2 = 0.2\ndphi2 = 0.18\n");
    static const char *const methods[] = {"dopri", "adams"};
    for (int m = 0; m < 2; m++) {
        char *csv[2];
        static const char *const fps[] = {"30", "7"};
        for (int k = 0; k < 2; k++) {
            char path[700];
            assert_int_equal(kick(NULL, NULL, "run '%s' --no-frames --set solver.method=%s "
                                  "--set render.fps=%s --out '%s/clock-%s'", lesson,
                                  methods[m], fps[k], tmp_root, fps[k]), 0);
            snprintf(path, sizeof path, "%s/clock-%s/clock/walk/steps.csv", tmp_root, fps[k]);
            csv[k] = slurp(path);
            assert_non_null(csv[k]);
        }
        if (strcmp(csv[0], csv[1]))
            fail_msg("solver.method = %s: steps.csv at 30 fps\n%s\nand at 7 fps\n%s",
                     methods[m], csv[0], csv[1]);
        free(csv[0]);
        free(csv[1]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(set_overrides_are_checked_together_in_any_order),
        cmocka_unit_test(set_works_on_every_subcommand),
        cmocka_unit_test(set_can_name_one_run),
        cmocka_unit_test(frame_limit_applies_only_when_pictures_are_drawn),
        cmocka_unit_test(reserved_run_names_are_refused_at_their_line),
        cmocka_unit_test(no_subcommand_writes_into_another_s_folder),
        cmocka_unit_test(stale_side_by_side_is_removed),
        cmocka_unit_test(one_run_side_by_side_links_the_run_s_files),
        cmocka_unit_test(runs_with_only_a_poster_are_side_by_side),
        cmocka_unit_test(a_run_that_draws_says_where_to_look),
        cmocka_unit_test(out_naming_a_file_fails_without_a_success_line),
        cmocka_unit_test(full_disk_fails_cleanly_and_keeps_the_previous_output),
        cmocka_unit_test(read_only_folder_fails_cleanly),
        cmocka_unit_test(summary_says_how_the_run_was_made),
        cmocka_unit_test(summary_says_whether_the_walk_settled),
        cmocka_unit_test(sweeps_measure_whether_the_walk_settled),
        cmocka_unit_test(sweeps_measure_the_swing_foot_s_lowest_point),
        cmocka_unit_test(the_frame_clock_changes_no_strike),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
