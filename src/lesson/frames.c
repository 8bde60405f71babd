/* frames.c - the frame clock of a run's settings (lesson.h): what
 * render.fps and render.slowdown make of the instants a run is sampled at.
 * Here, not in sim/, because the simulator reads no [render] setting: it is
 * handed the sampling interval (kick_sim_options.sample_dt). */
#include <math.h>

#include "lesson/lesson.h"

double kick_sample_dt(const struct kick_params *p)
{
    return 1.0 / (p->render.fps * p->render.slowdown);
}

double kick_recorded_samples(const struct kick_params *p)
{
    const double duration = fmin(p->run.duration, p->solver.max_time);
    const double per_s = 1.0 / kick_sample_dt(p);
    /* drawing: every frame's samples; numbers only: the frame clock */
    return ceil(duration * per_s - 1e-9) * (p->render.pictures ? kick_samples_per_frame(p) : 1) + 1;
}

int kick_samples_per_frame(const struct kick_params *p)
{
    const double frame_dt = kick_sample_dt(p);
    const double frames = fmax(1.0, fmin(p->run.duration, p->solver.max_time) / frame_dt);
    double k = ceil(frame_dt / KICK_PLOT_DT - 1e-9);
    k = fmin(k, fmax(1.0, floor(KICK_MAX_SAMPLES / frames)));
    return k < 1.0 ? 1 : (int)k;
}
