/* test_cli.c - the kick command as a user meets it: exit statuses, messages,
 * the output contract of docs/design.md, and that nothing good is ever lost. */
#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "kick_config.h"

#include "helpers.h"

/* ---- bad input -------------------------------------------------------- */

/* Every file of the bad-lesson table (tests/lesson/bad, each with its
 * `; expect: LINE: TEXT` lines): `kick check` exits 2 and prints each
 * expected message as FILE:LINE:, and `kick run` exits 2 writing nothing. */
static void bad_lessons_exit_2_with_their_messages_and_write_nothing(void **state)
{
    (void)state;
    char dir[512];
    snprintf(dir, sizeof dir, "%s/tests/lesson/bad", src_root);
    DIR *d = opendir(dir);
    assert_non_null(d);
    int files = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *dot = strrchr(e->d_name, '.');
        if (!dot || strcmp(dot, ".lesson"))
            continue;
        char path[1024], rel[1024];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        snprintf(rel, sizeof rel, "tests/lesson/bad/%s", e->d_name);
        char *text = slurp(path), *err = NULL;
        assert_non_null(text);
        int st = kick(NULL, &err, "check '%s'", rel);
        if (st != 2)
            fail_msg("%s: kick check exited %d, expected 2", rel, st);
        int expects = 0;
        for (char *p = strstr(text, "; expect:"); p; p = strstr(p + 1, "; expect:")) {
            int line = 0, used = 0;
            char want[512];
            if (sscanf(p, "; expect: %d: %n", &line, &used) < 1)
                continue;
            size_t k = 0;
            for (const char *q = p + used; *q && *q != '\n' && k + 1 < sizeof want; q++)
                want[k++] = *q;
            want[k] = '\0';
            char prefix[1100];
            if (line > 0)
                snprintf(prefix, sizeof prefix, "%s:%d: ", rel, line);
            else
                snprintf(prefix, sizeof prefix, "%s: ", rel);
            int found = 0;
            for (char *l = err; l && *l;) {
                char *nl = strchr(l, '\n');
                if (nl)
                    *nl = '\0';
                if (!strncmp(l, prefix, strlen(prefix)) && strstr(l, want))
                    found = 1;
                if (nl)
                    *nl = '\n';
                l = nl ? nl + 1 : NULL;
            }
            if (!found)
                fail_msg("%s: no message `%s...%s` in:\n%s", rel, prefix, want, err);
            expects++;
        }
        assert_true(expects >= 1);
        free(err);

        char out[512];
        snprintf(out, sizeof out, "%s/bad-out", tmp_root);
        /* as it would draw pictures: some limits (the frame count) hold only then */
        st = kick(NULL, NULL, "run '%s' --out '%s'", rel, out);
        if (st != 2)
            fail_msg("%s: kick run exited %d, expected 2", rel, st);
        assert_int_equal(count_entries(out), 0);
        free(text);
        files++;
    }
    closedir(d);
    assert_true(files >= 20);
}

static void missing_file_and_directory_are_refused(void **state)
{
    (void)state;
    char *err = NULL;
    assert_int_equal(kick(NULL, &err, "check lessons/no-such.lesson"), 2);
    assert_non_null(strstr(err, "lessons/no-such.lesson: "));
    free(err);
    assert_int_equal(kick(NULL, &err, "run lessons --no-frames --out '%s/o'", tmp_root), 2);
    assert_non_null(strstr(err, "lessons: "));
    free(err);
}

static void usage_errors_exit_2_and_help_has_an_example(void **state)
{
    (void)state;
    char *out = NULL, *err = NULL;
    assert_int_equal(kick(NULL, &err, "frobnicate"), 2);
    assert_non_null(strstr(err, "unknown command `frobnicate`"));
    free(err);
    assert_int_equal(kick(NULL, &err, "run lessons/02-first-step.lesson --bogus"), 2);
    assert_non_null(strstr(err, "unknown option `--bogus`"));
    free(err);
    const char *cmds[] = {"--help", "run --help", "check --help", "keys --help"};
    for (size_t i = 0; i < sizeof cmds / sizeof *cmds; i++) {
        assert_int_equal(kick(&out, NULL, "%s", cmds[i]), 0);
        assert_non_null(strstr(out, "example"));
        free(out);
    }
    assert_int_equal(kick(&out, NULL, "--version"), 0);
    assert_non_null(strstr(out, "kick "));
    free(out);
}

/* The four commands read their options by one table (cli/common.h): the
 * same words for an option without its value and for one they do not
 * take, and a lone `-` is a file name to each (kick run took it for an
 * option). */
static void every_command_reads_options_alike(void **state)
{
    (void)state;
    const char *cmds[] = {"run", "check", "fixpoint", "sweep"};
    for (size_t i = 0; i < sizeof cmds / sizeof *cmds; i++) {
        char *err = NULL;
        assert_int_equal(kick(NULL, &err, "%s lessons/02-first-step.lesson --set", cmds[i]), 2);
        if (!strstr(err, "kick: --set needs a value"))
            fail_msg("kick %s ... --set: %s", cmds[i], err);
        free(err);
        assert_int_equal(kick(NULL, &err, "%s lessons/02-first-step.lesson --bogus", cmds[i]), 2);
        if (!strstr(err, "kick: unknown option `--bogus`"))
            fail_msg("kick %s ... --bogus: %s", cmds[i], err);
        free(err);
        assert_int_equal(kick(NULL, &err, "%s -", cmds[i]), 2);
        if (!strstr(err, "-: cannot open the file"))
            fail_msg("kick %s -: %s", cmds[i], err);
        free(err);
    }
}

/* --no-pictures turns off every picture (its old name --no-frames still
 * works: docs/commands.md), and kick run refuses --jobs, which it used to
 * accept and ignore. */
static void no_pictures_draws_nothing_and_run_refuses_jobs(void **state)
{
    (void)state;
    char *err = NULL, path[700];
    const char *names[] = {"--no-pictures", "--no-frames"};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(kick(NULL, &err, "run lessons/02-first-step.lesson %s --out '%s/np%d'",
                              names[k], tmp_root, k), 0);
        free(err);
        snprintf(path, sizeof path, "%s/np%d/02-first-step/figure3/summary.txt", tmp_root, k);
        assert_int_equal(access(path, F_OK), 0);
        snprintf(path, sizeof path, "%s/np%d/02-first-step/figure3/poster.png", tmp_root, k);
        assert_int_equal(access(path, F_OK), -1);
    }
    assert_int_equal(kick(NULL, &err, "check lessons/02-first-step.lesson --no-pictures"), 0);
    free(err);
    assert_int_equal(kick(NULL, &err, "run lessons/02-first-step.lesson --no-pictures --jobs 2 "
                                      "--out '%s/jobs'", tmp_root), 2);
    if (!strstr(err, "--jobs is kick sweep's"))
        fail_msg("kick run --jobs 2: %s", err);
    free(err);
}

/* Each `NAME` after OPTION in the example line LINE (`--run gait`) is a
 * section `[KIND NAME]` of LESSON's text. */
static void example_names_exist(const char *line, const char *lesson, const char *text,
                                const char *option, const char *kind)
{
    for (const char *o = strstr(line, option); o; o = strstr(o + 1, option)) {
        char name[64], section[128];
        if (sscanf(o + strlen(option), " %63[A-Za-z0-9_]", name) != 1)
            continue;
        snprintf(section, sizeof section, "[%s %s]", kind, name);
        if (!strstr(text, section))
            fail_msg("the example `%s` names %s %s, which %s does not have", line, kind, name,
                     lesson);
    }
}

/* A teacher copies the help's examples: every lesson they name exists, with
 * the runs and sweeps they name. */
static void help_examples_name_what_exists(void **state)
{
    (void)state;
    const char *cmds[] = {"--help", "run --help", "check --help", "keys --help",
                          "fixpoint --help", "sweep --help"};
    int lessons = 0;
    for (size_t i = 0; i < sizeof cmds / sizeof *cmds; i++) {
        char *out = NULL;
        assert_int_equal(kick(&out, NULL, "%s", cmds[i]), 0);
        char *ex = strstr(out, "example");
        assert_non_null(ex);
        for (char *l = ex; l && *l;) {
            char *nl = strchr(l, '\n');
            if (nl)
                *nl = '\0';
            for (char *p = strstr(l, "lessons/"); p; p = strstr(p + 1, "lessons/")) {
                char lesson[256];
                if (sscanf(p, "%255[A-Za-z0-9_./-]", lesson) != 1 || !strstr(lesson, ".lesson")
                    || strchr(lesson, '*'))
                    continue;
                char path[512];
                snprintf(path, sizeof path, "%s/%s", src_root, lesson);
                char *text = slurp(path);
                if (!text)
                    fail_msg("`kick %s`: the example `%s` names %s, which does not exist",
                             cmds[i], l, lesson);
                example_names_exist(l, lesson, text, "--run", "run");
                example_names_exist(l, lesson, text, "--sweep", "sweep");
                free(text);
                lessons++;
            }
            l = nl ? nl + 1 : NULL;
        }
        free(out);
    }
    assert_true(lessons >= 4);
}

/* ---- the output contract ---------------------------------------------- */

static void run_writes_the_stable_output_files(void **state)
{
    (void)state;
    char path[512];
    assert_int_equal(kick(NULL, NULL, "run lessons/02-first-step.lesson --no-frames --out '%s/o'",
                          tmp_root), 0);
    snprintf(path, sizeof path, "%s/o/02-first-step/figure3/steps.csv", tmp_root);
    char *steps = slurp(path);
    assert_non_null(steps);
    assert_true(!strncmp(steps,
        "step,t,phi1_pre,phi2_pre,dphi1_pre,dphi2_pre,phi1_post,phi2_post,dphi1_post,"
        "dphi2_post,energy_pre,energy_post,impact_loss,actuator_work,step_length,"
        "impulse_normal,friction_needed,rock_back_share,rock_back_distance\n1,0.36",
        sizeof "step,t,phi1_pre,phi2_pre,dphi1_pre,dphi2_pre,phi1_post,phi2_post,dphi1_post,"
               "dphi2_post,energy_pre,energy_post,impact_loss,actuator_work,step_length,"
        "impulse_normal,friction_needed,rock_back_share,rock_back_distance\n1,0.36" - 1));
    free(steps);
    snprintf(path, sizeof path, "%s/o/02-first-step/figure3/trajectory.csv", tmp_root);
    char *traj = slurp(path);
    assert_non_null(traj);
    assert_true(!strncmp(traj, "t,step,phi1,phi2,dphi1,dphi2,l1,l2,hip_x,hip_y,foot_x,foot_y,"
                               "energy\n0,0,0.2,0.2,-2.165,0,1,1,",
                           sizeof "t,step,phi1,phi2,dphi1,dphi2,l1,l2,hip_x,hip_y,foot_x,foot_y,"
                                  "energy\n0,0,0.2,0.2,-2.165,0,1,1," - 1));
    free(traj);
    snprintf(path, sizeof path, "%s/o/02-first-step/figure3/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, "\nsteps = 1\n"));
    assert_non_null(strstr(sum, "\noutcome = fell\n"));
    assert_non_null(strstr(sum, "\nreason = fell: tipped backwards"));
    assert_non_null(strstr(sum, "\nt_end = "));
    assert_non_null(strstr(sum, "\ndistance = 0.39"));
    assert_non_null(strstr(sum, "\nspeed = "));
    free(sum);
    /* no temporary folder is left behind */
    snprintf(path, sizeof path, "%s/o/02-first-step", tmp_root);
    assert_int_equal(count_entries(path), 1);
}

/* The program loads its renderer (kick-render.so beside it) only to draw:
 * a copy of kick without the module still writes numbers with --no-frames,
 * and a run that draws exits 1 naming the missing module and writing
 * nothing. */
static void renderer_is_loaded_only_to_draw(void **state)
{
    (void)state;
    if (!KICK_HAVE_RENDER)
        skip();
    char dir[512], cmd[1200], path[700], bin[600];
    snprintf(dir, sizeof dir, "%s/alone", tmp_root);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s' && cp '%s' '%s/kick'", dir, kick_bin, dir);
    assert_int_equal(system(cmd), 0);
    snprintf(bin, sizeof bin, "%s/kick", dir);
    const char *saved = kick_bin;
    kick_bin = bin;
    const int numbers = kick(NULL, NULL, "run lessons/02-first-step.lesson --no-frames --out '%s/n'",
                             tmp_root);
    char *err = NULL;
    const int drawing = kick(NULL, &err, "run lessons/02-first-step.lesson --out '%s/f'", tmp_root);
    kick_bin = saved; /* before any assertion: the other tests use it */
    assert_int_equal(numbers, 0);
    assert_int_equal(drawing, 1);
    snprintf(path, sizeof path, "%s/n/02-first-step/figure3/steps.csv", tmp_root);
    char *steps = slurp(path);
    assert_non_null(steps);
    free(steps);
    assert_non_null(strstr(err, "kick-render.so could not be loaded"));
    assert_non_null(strstr(err, "--no-pictures"));
    free(err);
    snprintf(path, sizeof path, "%s/f/02-first-step/figure3", tmp_root);
    struct stat st;
    assert_int_not_equal(stat(path, &st), 0);
}

/* A run that fails (here: CVODE gives up) exits 1 with CVODE's message and
 * leaves the earlier good output of the same run byte for byte. */
static void failed_run_keeps_the_previous_output(void **state)
{
    (void)state;
    char lesson[512], steps[512];
    snprintf(lesson, sizeof lesson, "%s/keep.lesson", tmp_root);
    write_file(lesson, "[run r]\nsteps = 1\n");
    assert_int_equal(kick(NULL, NULL, "run '%s' --no-frames --out '%s/k'", lesson, tmp_root), 0);
    snprintf(steps, sizeof steps, "%s/k/keep/r/steps.csv", tmp_root);
    char *before = slurp(steps);
    assert_non_null(before);
    assert_non_null(strstr(before, "\n1,"));

    write_file(lesson, "[solver]\nrtol = 1e-13\natol = 1e-13\nmax_steps = 10\n"
                       "[run r]\nsteps = 1\n");
    char *err = NULL;
    assert_int_equal(kick(NULL, &err, "run '%s' --no-frames --out '%s/k'", lesson, tmp_root), 1);
    assert_non_null(strstr(err, "CVODE"));
    assert_non_null(strstr(err, "mxstep"));
    /* and says what was kept, and where */
    char kept[700];
    snprintf(kept, sizeof kept, "nothing in %s/k/keep/ was replaced: r/ is as it was, from the "
             "earlier run", tmp_root);
    assert_non_null(strstr(err, kept));
    free(err);
    char *after = slurp(steps);
    assert_non_null(after);
    assert_string_equal(after, before);
    free(before);
    free(after);
}

/* An output folder that climbs through ".." is refused before anything is
 * written; run names and lesson stems cannot climb either (the bad-lesson
 * table has run names with '/' and ".."). */
static void out_through_dotdot_is_refused(void **state)
{
    (void)state;
    char *err = NULL;
    assert_int_equal(kick(NULL, &err, "run lessons/02-first-step.lesson --no-frames --out "
                                      "'%s/a/../../escape'", tmp_root), 1);
    assert_non_null(strstr(err, "must not go up through"));
    free(err);
    char path[600];
    snprintf(path, sizeof path, "%s/a", tmp_root);
    assert_int_equal(count_entries(path), 0);
    assert_int_equal(access(path, F_OK), -1);
}

/* A symbolic link planted inside the output folder is not followed. */
static void symlink_inside_out_is_not_followed(void **state)
{
    (void)state;
    char out[512], elsewhere[512], link[600];
    snprintf(out, sizeof out, "%s/s", tmp_root);
    snprintf(elsewhere, sizeof elsewhere, "%s/elsewhere", tmp_root);
    snprintf(link, sizeof link, "%s/02-first-step", out);
    mkdir(out, 0777);
    mkdir(elsewhere, 0777);
    assert_int_equal(symlink(elsewhere, link), 0);
    char *err = NULL;
    assert_int_equal(kick(NULL, &err, "run lessons/02-first-step.lesson --no-frames --out '%s'",
                          out), 1);
    assert_non_null(strstr(err, "symbolic link"));
    free(err);
    assert_int_equal(count_entries(elsewhere), 0);
}

/* SIGINT or SIGTERM while frames render: exit 128 + signal, no partial or
 * temporary folder left, the previous output of the run untouched. */
static void interrupt_while_rendering(int sig)
{
    char lesson[512], out[512], steps[700], cmd[2048], pidfile[600];
    snprintf(lesson, sizeof lesson, "%s/long.lesson", tmp_root);
    snprintf(out, sizeof out, "%s/int%d", tmp_root, sig);
    write_file(lesson, "[render]\nwidth = 640\nheight = 360\nslowdown = 8\npictures = walker slide\n"
                       "[run r]\nsteps = 1\nduration = 5\n");
    /* a good earlier output, numbers only */
    assert_int_equal(kick(NULL, NULL, "run '%s' --no-frames --out '%s'", lesson, out), 0);
    snprintf(steps, sizeof steps, "%s/long/r/steps.csv", out);
    char *before = slurp(steps);
    assert_non_null(before);

    /* now with frames; interrupt once the temporary folder has frames */
    snprintf(pidfile, sizeof pidfile, "%s/pid", tmp_root);
    snprintf(cmd, sizeof cmd, "'%s' run '%s' --out '%s' >/dev/null 2>&1 & echo $! > '%s'; wait $!",
             kick_bin, lesson, out, pidfile);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    long pid = 0;
    char tmpframes[800];
    int seen = 0;
    for (int i = 0; i < 600 && !seen; i++) {
        usleep(20000);
        FILE *pf = fopen(pidfile, "r");
        if (pf) {
            if (fscanf(pf, "%ld", &pid) != 1)
                pid = 0;
            fclose(pf);
        }
        snprintf(tmpframes, sizeof tmpframes, "ls -d '%s'/long/.r.tmp-*/walker/frame_00003.png "
                 ">/dev/null 2>&1", out);
        seen = pid > 0 && system(tmpframes) == 0;
    }
    assert_true(seen);
    kill((pid_t)pid, sig);
    int st = pclose(p);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 128 + sig);
    /* nothing left behind, the old output as it was */
    snprintf(tmpframes, sizeof tmpframes, "%s/long", out);
    assert_int_equal(count_entries(tmpframes), 1);
    char *after = slurp(steps);
    assert_non_null(after);
    assert_string_equal(after, before);
    char walker[800];
    snprintf(walker, sizeof walker, "%s/long/r/walker", out);
    assert_int_equal(count_entries(walker), 0);
    free(before);
    free(after);
}

static void sigint_while_rendering_leaves_no_partial_output(void **state)
{
    (void)state;
    if (!KICK_HAVE_RENDER)
        skip();
    interrupt_while_rendering(SIGINT);
}

static void sigterm_while_rendering_leaves_no_partial_output(void **state)
{
    (void)state;
    if (!KICK_HAVE_RENDER)
        skip();
    interrupt_while_rendering(SIGTERM);
}

/* docs/lessons.md's key reference is what the parser's table says (of
 * the build the README sets up: with video, whose default pictures differ). */
static void key_reference_in_the_docs_matches_the_parser(void **state)
{
    (void)state;
    if (!KICK_HAVE_VIDEO)
        skip();
    char *out = NULL, path[600];
    assert_int_equal(kick(&out, NULL, "keys --markdown"), 0);
    snprintf(path, sizeof path, "%s/docs/lessons.md", src_root);
    char *readme = slurp(path);
    assert_non_null(readme);
    char *a = strstr(readme, "<!-- keys:begin -->\n"), *b = strstr(readme, "<!-- keys:end -->");
    assert_non_null(a);
    assert_non_null(b);
    a += strlen("<!-- keys:begin -->\n");
    *b = '\0';
    if (strcmp(a, out))
        fail_msg("docs/lessons.md's key reference is stale: run .ci/update-keys build/kick");
    assert_non_null(strstr(out, "| `[model]` | `hip_mass` | kg |"));
    free(out);
    free(readme);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bad_lessons_exit_2_with_their_messages_and_write_nothing),
        cmocka_unit_test(missing_file_and_directory_are_refused),
        cmocka_unit_test(usage_errors_exit_2_and_help_has_an_example),
        cmocka_unit_test(every_command_reads_options_alike),
        cmocka_unit_test(no_pictures_draws_nothing_and_run_refuses_jobs),
        cmocka_unit_test(help_examples_name_what_exists),
        cmocka_unit_test(run_writes_the_stable_output_files),
        cmocka_unit_test(renderer_is_loaded_only_to_draw),
        cmocka_unit_test(failed_run_keeps_the_previous_output),
        cmocka_unit_test(symlink_inside_out_is_not_followed),
        cmocka_unit_test(out_through_dotdot_is_refused),
        cmocka_unit_test(key_reference_in_the_docs_matches_the_parser),
        cmocka_unit_test(sigint_while_rendering_leaves_no_partial_output),
        cmocka_unit_test(sigterm_while_rendering_leaves_no_partial_output),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
