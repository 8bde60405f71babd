/* continue_gait.c - follow a run's period-one gait along one setting (not a
 * test: a tool behind issue 4's findings, e.g. the mass ratio m/M).
 *
 *   continue_gait LESSON [--run NAME] SECTION.KEY FROM TO COUNT
 *
 * Finds the gait at FROM from the run's state, then at each next value
 * starts Newton from the previous gait (natural continuation), and prints
 * one line per value: the gait, its two largest eigenvalues, stable or not;
 * it stops where the gait is lost (Newton fails), saying how far it got.
 * Values are spaced geometrically when FROM and TO are both positive and
 * differ by more than a factor 10, else evenly. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"

int main(int argc, char **argv)
{
    const char *lesson = NULL, *run = NULL, *key = NULL;
    double from = 0, to = 0;
    int count = 0, k = 1;
    if (argc > 1)
        lesson = argv[k++];
    if (k + 1 < argc && !strcmp(argv[k], "--run")) {
        run = argv[k + 1];
        k += 2;
    }
    if (k + 3 < argc) {
        key = argv[k];
        from = atof(argv[k + 1]);
        to = atof(argv[k + 2]);
        count = atoi(argv[k + 3]);
    }
    if (!lesson || !key || count < 1) {
        fprintf(stderr, "usage: continue_gait LESSON [--run NAME] SECTION.KEY FROM TO COUNT\n");
        return 2;
    }
    char section[32];
    const char *dot = strchr(key, '.');
    if (!dot || dot - key >= (long)sizeof section) {
        fprintf(stderr, "continue_gait: %s is not SECTION.KEY\n", key);
        return 2;
    }
    memcpy(section, key, (size_t)(dot - key));
    section[dot - key] = '\0';

    struct kick_lesson L;
    struct kick_diags d = {0};
    if (kick_lesson_load(lesson, &L, &d)) {
        kick_diags_print(&d, stderr);
        return 2;
    }
    const struct kick_run *r = run ? kick_lesson_find_run(&L, run) : &L.runs[0];
    if (!r) {
        fprintf(stderr, "continue_gait: no run %s\n", run);
        return 2;
    }
    const int geometric = from > 0 && to > 0 && (to / from > 10 || from / to > 10);
    double x[KICK_STRIDE_MAX_DIM];
    int have = 0, n_prev = 0, status = 0;
    for (int i = 0; i < count; i++) {
        const double t = count > 1 ? (double)i / (count - 1) : 0.0;
        const double v = geometric ? from * pow(to / from, t) : from + t * (to - from);
        char text[64], err[512];
        struct kick_params p = r->params;
        struct kick_stride_map m;
        struct kick_fixpoint fp;
        snprintf(text, sizeof text, "%.10g", v);
        if (kick_params_set(&p, section, dot + 1, text, err, sizeof err)
            || kick_stride_init(&m, &p, err, sizeof err)) {
            printf("%s = %s: %s\n", key, text, err);
            status = 1;
            break;
        }
        if (!have || m.n != n_prev)
            kick_stride_guess(&m, x);
        n_prev = m.n;
        if (kick_fixpoint_solve(&m, x, NULL, &fp) != 0) {
            printf("%s = %s: gait lost: %s\n", key, text, fp.message);
            status = 1;
            break;
        }
        have = 1;
        memcpy(x, fp.x, sizeof x);
        printf("%s = %-10s alpha %.5f dphi1 %.5f dphi2 %.5f T %.4f s step %.4f m "
               "loss %.4g J CoT %.4g | lambda %.4f%+.4fi %.4f%+.4fi | max %.4f %s\n",
               key, text, fp.alpha, fp.dphi1, fp.dphi2, fp.period, fp.step_length,
               fp.impact_loss, fp.cost_of_transport, fp.eig_re[0], fp.eig_im[0],
               fp.n > 1 ? fp.eig_re[1] : 0.0, fp.n > 1 ? fp.eig_im[1] : 0.0, fp.lambda_max,
               fp.stable ? "stable" : "UNSTABLE");
        fflush(stdout);
    }
    kick_lesson_free(&L);
    return status;
}
