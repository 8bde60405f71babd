/* gl_group.h - the renderer started once for a cmocka group and ended after
 * it (test_render.c, and the figure tests through picture.h). */
#ifndef KICK_TESTS_RENDER_GL_GROUP_H
#define KICK_TESTS_RENDER_GL_GROUP_H

#include <stdio.h>

#include "render/render.h"

static inline int group_setup(void **state)
{
    (void)state;
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "kick_render_init: %s\n", err);
        return -1;
    }
    return 0;
}

static inline int group_teardown(void **state)
{
    (void)state;
    kick_render_shutdown();
    return 0;
}

#endif
