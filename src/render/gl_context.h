/* gl_context.h - what the renderer asks of a platform: one GL context.
 *
 * gl.c draws every picture through this interface and nothing else of the
 * platform: it asks for a context once (current in the calling thread, the
 * one that draws), asks it for GL's entry points by name, and draws into
 * frame buffer objects of its own, reading them back with glReadPixels; the
 * context's own drawing surface is never used. Only the calls both OpenGL
 * 2.1 and OpenGL ES 3.0 (WebGL 2) have are made: shaders in the dialect
 * kick_gl_context_es() names, vertices in buffer objects.
 *
 * One backend is built in, one file implementing the five functions below:
 * gl_osmesa.c (OSMesa, off-screen, llvmpipe) today. A second one, WebGL 2
 * in the browser, is gl_webgl.c: emscripten_webgl_create_context (WebGL 2,
 * no depth, stencil or antialias, preserveDrawingBuffer) and
 * emscripten_webgl_make_context_current in create, emscripten_webgl_get_
 * proc_address in proc, kick_gl_context_es() 1; the build picks the file
 * (src/render/meson.build). tests/layers checks that no other file of
 * render/ includes a platform's header.
 */
#ifndef KICK_RENDER_GL_CONTEXT_H
#define KICK_RENDER_GL_CONTEXT_H

#include <stddef.h>

typedef void (*kick_gl_proc)(void);

/* Creates the process's context and makes it current in the calling
 * thread: 0, or -1 with a message in ERR. Called once, before any GL call. */
int kick_gl_context_create(char *err, size_t errlen);
/* Destroys it (nothing when there is none). */
void kick_gl_context_destroy(void);
/* GL's function NAME ("glGenFramebuffers"), NULL when the context has none. */
kick_gl_proc kick_gl_context_proc(const char *name);
/* 1: OpenGL ES 3.0 (WebGL 2, GLSL ES 3.00); 0: OpenGL 2.1 (GLSL 1.20). */
int kick_gl_context_es(void);
/* The backend's name, for messages ("OSMesa"). */
const char *kick_gl_context_name(void);

#endif
