/* gl_osmesa.c - the renderer's GL context from OSMesa (see gl_context.h):
 * off-screen, drawn by llvmpipe in the calling thread. */
#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static OSMesaContext ctx;
static unsigned char dummy[4 * 4 * 4];

int kick_gl_context_create(char *err, size_t errlen)
{
    /* llvmpipe rasterizes in this thread, not in threads of its own (one per
     * core by default), unless the user's environment says otherwise. While
     * frames are drawn, the encoder threads keep every core busy, so
     * llvmpipe's threads only added hand-overs (a barrier each frame) and
     * contention. PNG frames without video, 4 alternating rounds: lesson 4
     * 3.41 s against 3.75 s, lesson 9 9.74 s against 10.32 s; drawing and
     * reading back alone (bench slide) 528 frames/s against 434; the default
     * pictures, with MP4, within the noise. The pixels do not depend on it.
     * The commands call this before they start threads of their own: getenv
     * elsewhere is not safe against a setenv. */
    (void)setenv("LP_NUM_THREADS", "0", 0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!ctx) {
        snprintf(err, errlen, "OSMesa: cannot create a GL 2.1 context");
        return -1;
    }
    /* The context's own buffer is never drawn into: gl.c's frame buffer
     * objects are. */
    if (!OSMesaMakeCurrent(ctx, dummy, GL_UNSIGNED_BYTE, 4, 4)) {
        snprintf(err, errlen, "OSMesa: cannot make the context current");
        kick_gl_context_destroy();
        return -1;
    }
    return 0;
}

void kick_gl_context_destroy(void)
{
    if (ctx)
        OSMesaDestroyContext(ctx);
    ctx = NULL;
}

kick_gl_proc kick_gl_context_proc(const char *name)
{
    return (kick_gl_proc)OSMesaGetProcAddress(name);
}

int kick_gl_context_es(void) { return 0; }

const char *kick_gl_context_name(void) { return "OSMesa"; }
