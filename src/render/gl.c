/* gl.c - frame buffer objects, the shader, the atlas (see gl.h), drawn
 * through the platform's context (gl_context.h). */
#include "render/gl.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/integer.h"
#include "render/gl_context.h"

#define ATLAS_SIZE 2048
#define MAX_LAYERS 16

struct layer {
    GLuint fbo, rbo;
    int w, h, samples;
};

static struct {
    int context;              /* kick_gl_context_create succeeded */
    GLuint prog, atlas;
    GLuint vbo, ibo;          /* the quads' vertices, their indices */
    GLint loc_size, loc_tex;
    GLuint fbo, rbo;          /* what is drawn into */
    GLuint fbo_res, rbo_res;  /* resolve target when multisampled */
    int w, h, samples, want_samples;
    size_t index_quads;       /* how many quads the index buffer holds */
    struct layer layers[MAX_LAYERS + 1]; /* [0] unused */
} g;

static PFNGLGENFRAMEBUFFERSPROC pGenFramebuffers;
static PFNGLBINDFRAMEBUFFERPROC pBindFramebuffer;
static PFNGLDELETEFRAMEBUFFERSPROC pDeleteFramebuffers;
static PFNGLGENRENDERBUFFERSPROC pGenRenderbuffers;
static PFNGLBINDRENDERBUFFERPROC pBindRenderbuffer;
static PFNGLDELETERENDERBUFFERSPROC pDeleteRenderbuffers;
static PFNGLRENDERBUFFERSTORAGEPROC pRenderbufferStorage;
static PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC pRenderbufferStorageMultisample;
static PFNGLFRAMEBUFFERRENDERBUFFERPROC pFramebufferRenderbuffer;
static PFNGLCHECKFRAMEBUFFERSTATUSPROC pCheckFramebufferStatus;
static PFNGLBLITFRAMEBUFFERPROC pBlitFramebuffer;
static PFNGLCREATESHADERPROC pCreateShader;
static PFNGLSHADERSOURCEPROC pShaderSource;
static PFNGLCOMPILESHADERPROC pCompileShader;
static PFNGLGETSHADERIVPROC pGetShaderiv;
static PFNGLGETSHADERINFOLOGPROC pGetShaderInfoLog;
static PFNGLCREATEPROGRAMPROC pCreateProgram;
static PFNGLATTACHSHADERPROC pAttachShader;
static PFNGLBINDATTRIBLOCATIONPROC pBindAttribLocation;
static PFNGLLINKPROGRAMPROC pLinkProgram;
static PFNGLGETPROGRAMIVPROC pGetProgramiv;
static PFNGLGETPROGRAMINFOLOGPROC pGetProgramInfoLog;
static PFNGLUSEPROGRAMPROC pUseProgram;
static PFNGLDELETEPROGRAMPROC pDeleteProgram;
static PFNGLDELETESHADERPROC pDeleteShader;
static PFNGLGETUNIFORMLOCATIONPROC pGetUniformLocation;
static PFNGLUNIFORM2FPROC pUniform2f;
static PFNGLUNIFORM1IPROC pUniform1i;
static PFNGLVERTEXATTRIBPOINTERPROC pVertexAttribPointer;
static PFNGLENABLEVERTEXATTRIBARRAYPROC pEnableVertexAttribArray;
static PFNGLBLENDFUNCSEPARATEPROC pBlendFuncSeparate;
static PFNGLGENBUFFERSPROC pGenBuffers;
static PFNGLBINDBUFFERPROC pBindBuffer;
static PFNGLBUFFERDATAPROC pBufferData;
static PFNGLDELETEBUFFERSPROC pDeleteBuffers;

struct proc {
    const char *name;
    void **slot;
};
#define P(fn) {"gl" #fn, (void **)&p##fn}
static const struct proc procs[] = {
    P(GenFramebuffers), P(BindFramebuffer), P(DeleteFramebuffers), P(GenRenderbuffers),
    P(BindRenderbuffer), P(DeleteRenderbuffers), P(RenderbufferStorage),
    P(RenderbufferStorageMultisample), P(FramebufferRenderbuffer), P(CheckFramebufferStatus),
    P(BlitFramebuffer), P(CreateShader), P(ShaderSource), P(CompileShader), P(GetShaderiv),
    P(GetShaderInfoLog), P(CreateProgram), P(AttachShader), P(BindAttribLocation),
    P(LinkProgram), P(GetProgramiv), P(GetProgramInfoLog), P(UseProgram), P(DeleteProgram),
    P(DeleteShader), P(GetUniformLocation), P(Uniform2f), P(Uniform1i), P(VertexAttribPointer),
    P(EnableVertexAttribArray), P(BlendFuncSeparate), P(GenBuffers), P(BindBuffer),
    P(BufferData), P(DeleteBuffers),
};

/* The shaders are written once for both dialects: each begins with the
 * prelude of the context's (kick_gl_context_es), which names what differs
 * between GLSL 1.20 and GLSL ES 3.00. */
static const char *const prelude_gl21 =
    "#version 120\n"
    "#define VS_IN attribute\n"
    "#define VS_OUT varying\n"
    "#define FS_IN varying\n"
    "#define FS_OUT\n"
    "#define FRAG_COLOR gl_FragColor\n"
    "#define TEXTURE texture2D\n";
/* highp: distances reach 1920 px. */
static const char *const prelude_es3 =
    "#version 300 es\n"
    "precision highp float;\n"
    "#define VS_IN in\n"
    "#define VS_OUT out\n"
    "#define FS_IN in\n"
    "#define FS_OUT out vec4 frag_color;\n"
    "#define FRAG_COLOR frag_color\n"
    "#define TEXTURE texture\n";

static const char *vs_src =
    "VS_IN vec2 a_pos;\n"
    "VS_IN vec2 a_local;\n"
    "VS_IN vec4 a_shape;\n"
    "VS_IN vec4 a_color;\n"
    "uniform vec2 u_size;\n"
    "VS_OUT vec2 v_local;\n"
    "VS_OUT vec4 v_shape;\n"
    "VS_OUT vec4 v_color;\n"
    "void main() {\n"
    "  v_local = a_local; v_shape = a_shape; v_color = a_color;\n"
    "  gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);\n"
    "}\n";

/* Rounded box distance: negative inside; coverage is a one-pixel ramp. */
static const char *fs_src =
    "uniform sampler2D u_tex;\n"
    "FS_IN vec2 v_local;\n"
    "FS_IN vec4 v_shape;\n"
    "FS_IN vec4 v_color;\n"
    "FS_OUT\n"
    "void main() {\n"
    "  float cov;\n"
    "  if (v_shape.w < -1.5) {\n"
    "    cov = 1.0;\n"
    "  } else if (v_shape.w < 0.0) {\n"
    "    cov = TEXTURE(u_tex, v_local).r;\n"
    "  } else {\n"
    "    vec2 q = abs(v_local) - v_shape.xy + v_shape.z;\n"
    "    float d = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - v_shape.z;\n"
    "    if (v_shape.w > 0.0) d = abs(d + v_shape.w) - v_shape.w;\n"
    "    cov = clamp(0.5 - d, 0.0, 1.0);\n"
    "  }\n"
    "  FRAG_COLOR = vec4(v_color.rgb, v_color.a * cov);\n"
    "}\n";

static GLuint compile(GLenum type, const char *src, char *err, size_t errlen)
{
    GLuint s = pCreateShader(type);
    const char *parts[2] = {kick_gl_context_es() ? prelude_es3 : prelude_gl21, src};
    pShaderSource(s, 2, parts, NULL);
    pCompileShader(s);
    GLint ok = 0;
    pGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        pGetShaderInfoLog(s, sizeof log, NULL, log);
        snprintf(err, errlen, "shader does not compile: %s", log);
        pDeleteShader(s);
        return 0;
    }
    return s;
}

int kick_gl_ready(void) { return g.context; }
int kick_gl_atlas_size(void) { return ATLAS_SIZE; }

int kick_gl_init(char *err, size_t errlen)
{
    if (g.context)
        return 0;
    if (kick_gl_context_create(err, errlen))
        return -1;
    g.context = 1;
    for (size_t i = 0; i < sizeof procs / sizeof procs[0]; i++) {
        *procs[i].slot = (void *)kick_gl_context_proc(procs[i].name);
        if (!*procs[i].slot) {
            snprintf(err, errlen, "%s: %s is missing", kick_gl_context_name(), procs[i].name);
            kick_gl_shutdown();
            return -1;
        }
    }
    GLuint vs = compile(GL_VERTEX_SHADER, vs_src, err, errlen);
    GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, fs_src, err, errlen) : 0;
    if (!vs || !fs) {
        kick_gl_shutdown();
        return -1;
    }
    g.prog = pCreateProgram();
    pAttachShader(g.prog, vs);
    pAttachShader(g.prog, fs);
    pBindAttribLocation(g.prog, 0, "a_pos");
    pBindAttribLocation(g.prog, 1, "a_local");
    pBindAttribLocation(g.prog, 2, "a_shape");
    pBindAttribLocation(g.prog, 3, "a_color");
    pLinkProgram(g.prog);
    pDeleteShader(vs);
    pDeleteShader(fs);
    GLint ok = 0;
    pGetProgramiv(g.prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        pGetProgramInfoLog(g.prog, sizeof log, NULL, log);
        snprintf(err, errlen, "shader does not link: %s", log);
        kick_gl_shutdown();
        return -1;
    }
    pUseProgram(g.prog);
    g.loc_size = pGetUniformLocation(g.prog, "u_size");
    g.loc_tex = pGetUniformLocation(g.prog, "u_tex");
    pUniform1i(g.loc_tex, 0);

    glGenTextures(1, &g.atlas);
    glBindTexture(GL_TEXTURE_2D, g.atlas);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    uint8_t *zero = calloc((size_t)ATLAS_SIZE * ATLAS_SIZE, 1);
    if (!zero) {
        snprintf(err, errlen, "out of memory");
        kick_gl_shutdown();
        return -1;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, ATLAS_SIZE, ATLAS_SIZE, 0, GL_RED, GL_UNSIGNED_BYTE, zero);
    free(zero);
    /* Nearest, not linear: every glyph quad lies on whole pixels (text.c's
     * emit_glyph puts it there), so a fragment's centre is a texel's
     * centre and both filters read the same value (all nine lessons'
     * outputs are byte-identical either way). llvmpipe samples the atlas
     * for every fragment, shapes too, and its bilinear filter cost about
     * 0.3-0.8 ms of CPU on a 1080p frame. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glEnable(GL_BLEND);
    pBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (GLuint i = 0; i < 4; i++)
        pEnableVertexAttribArray(i);
    /* Vertices go through buffer objects (WebGL has no client arrays). */
    pGenBuffers(1, &g.vbo);
    pGenBuffers(1, &g.ibo);
    pBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    pBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);

    const char *ms = getenv("KICK_MSAA");
    if (!ms || kick_int_parse_int(ms, 0, 64, &g.want_samples) != KICK_INT_OK)
        g.want_samples = 0;
    if (g.want_samples > 0) {
        GLint max = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max);
        if (g.want_samples > max)
            g.want_samples = max;
    }
    return 0;
}

static void drop_target(void)
{
    if (g.fbo) pDeleteFramebuffers(1, &g.fbo);
    if (g.rbo) pDeleteRenderbuffers(1, &g.rbo);
    if (g.fbo_res) pDeleteFramebuffers(1, &g.fbo_res);
    if (g.rbo_res) pDeleteRenderbuffers(1, &g.rbo_res);
    g.fbo = g.rbo = g.fbo_res = g.rbo_res = 0;
    g.w = g.h = 0;
}

void kick_gl_shutdown(void)
{
    if (!g.context)
        return;
    if (pDeleteFramebuffers) {
        drop_target();
        for (int i = 1; i <= MAX_LAYERS; i++)
            kick_gl_layer_free(i);
    }
    if (g.atlas)
        glDeleteTextures(1, &g.atlas);
    if (g.prog && pDeleteProgram)
        pDeleteProgram(g.prog);
    if (g.vbo && pDeleteBuffers)
        pDeleteBuffers(1, &g.vbo);
    if (g.ibo && pDeleteBuffers)
        pDeleteBuffers(1, &g.ibo);
    kick_gl_context_destroy();
    memset(&g, 0, sizeof g);
}

static int make_target(int w, int h, char *err, size_t errlen)
{
    drop_target();
    GLint max = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max);
    if (w > max || h > max) {
        snprintf(err, errlen, "picture %dx%d is larger than GL allows (%d)", w, h, max);
        return -1;
    }
    g.samples = g.want_samples;
    pGenFramebuffers(1, &g.fbo);
    pGenRenderbuffers(1, &g.rbo);
    pBindRenderbuffer(GL_RENDERBUFFER, g.rbo);
    if (g.samples > 0)
        pRenderbufferStorageMultisample(GL_RENDERBUFFER, g.samples, GL_RGBA8, w, h);
    else
        pRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    pBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
    pFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.rbo);
    if (pCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(err, errlen, "GL: frame buffer %dx%d incomplete", w, h);
        drop_target();
        return -1;
    }
    if (g.samples > 0) {
        pGenFramebuffers(1, &g.fbo_res);
        pGenRenderbuffers(1, &g.rbo_res);
        pBindRenderbuffer(GL_RENDERBUFFER, g.rbo_res);
        pRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        pBindFramebuffer(GL_FRAMEBUFFER, g.fbo_res);
        pFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.rbo_res);
        pBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
    }
    g.w = w;
    g.h = h;
    return 0;
}

/* Binds FBO (W x H) for drawing, clears it to RGB unless NULL. */
static void bind_for_drawing(GLuint fbo, int w, int h, const uint8_t *rgb)
{
    pBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    pUseProgram(g.prog);
    pUniform2f(g.loc_size, (float)w, (float)h);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.atlas);
    if (rgb) {
        glClearColor(rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
}

int kick_gl_begin(int w, int h, const uint8_t rgb[3], char *err, size_t errlen)
{
    if (!g.context) {
        snprintf(err, errlen, "rendering is not initialised");
        return -1;
    }
    if ((w != g.w || h != g.h) && make_target(w, h, err, errlen))
        return -1;
    bind_for_drawing(g.fbo, w, h, rgb);
    return 0;
}

int kick_gl_layer_new(int w, int h, char *err, size_t errlen)
{
    if (!g.context) {
        snprintf(err, errlen, "rendering is not initialised");
        return -1;
    }
    for (int i = 1; i <= MAX_LAYERS; i++) {
        struct layer *l = &g.layers[i];
        if (l->fbo)
            continue;
        l->samples = g.want_samples;
        pGenFramebuffers(1, &l->fbo);
        pGenRenderbuffers(1, &l->rbo);
        pBindRenderbuffer(GL_RENDERBUFFER, l->rbo);
        if (l->samples > 0)
            pRenderbufferStorageMultisample(GL_RENDERBUFFER, l->samples, GL_RGBA8, w, h);
        else
            pRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        pBindFramebuffer(GL_FRAMEBUFFER, l->fbo);
        pFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, l->rbo);
        if (pCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            snprintf(err, errlen, "GL: layer %dx%d incomplete", w, h);
            kick_gl_layer_free(i);
            return -1;
        }
        l->w = w;
        l->h = h;
        return i;
    }
    snprintf(err, errlen, "GL: more than %d layers", MAX_LAYERS);
    return -1;
}

void kick_gl_layer_free(int id)
{
    if (id < 1 || id > MAX_LAYERS || !g.context)
        return;
    struct layer *l = &g.layers[id];
    if (l->fbo)
        pDeleteFramebuffers(1, &l->fbo);
    if (l->rbo)
        pDeleteRenderbuffers(1, &l->rbo);
    memset(l, 0, sizeof *l);
}

int kick_gl_begin_layer(int id, const uint8_t *rgb, char *err, size_t errlen)
{
    if (id < 1 || id > MAX_LAYERS || !g.layers[id].fbo) {
        snprintf(err, errlen, "GL: no layer %d", id);
        return -1;
    }
    struct layer *l = &g.layers[id];
    bind_for_drawing(l->fbo, l->w, l->h, rgb);
    return 0;
}

int kick_gl_begin_from_layer(int id, int w, int h, char *err, size_t errlen)
{
    if (id < 1 || id > MAX_LAYERS || !g.layers[id].fbo) {
        snprintf(err, errlen, "GL: no layer %d", id);
        return -1;
    }
    struct layer *l = &g.layers[id];
    if (l->w != w || l->h != h) {
        snprintf(err, errlen, "GL: layer %d is %dx%d, not %dx%d", id, l->w, l->h, w, h);
        return -1;
    }
    if ((w != g.w || h != g.h) && make_target(w, h, err, errlen))
        return -1;
    glDisable(GL_SCISSOR_TEST);
    pBindFramebuffer(GL_READ_FRAMEBUFFER, l->fbo);
    pBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fbo);
    pBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    bind_for_drawing(g.fbo, w, h, NULL);
    return 0;
}

/* The index buffer: quad q is triangles (4q, 4q+1, 4q+2) and (4q, 4q+2, 4q+3). */
static int ensure_index(size_t nquads)
{
    if (nquads <= g.index_quads)
        return 0;
    size_t n = nquads < 16384 ? 16384 : nquads;
    if (n > 16384)
        return -1; /* 16-bit indices: the canvas never sends more */
    uint16_t *ix = malloc(n * 6 * sizeof *ix);
    if (!ix)
        return -1;
    for (size_t q = 0; q < n; q++) {
        uint16_t b = (uint16_t)(4 * q);
        uint16_t *p = ix + 6 * q;
        p[0] = b; p[1] = (uint16_t)(b + 1); p[2] = (uint16_t)(b + 2);
        p[3] = b; p[4] = (uint16_t)(b + 2); p[5] = (uint16_t)(b + 3);
    }
    pBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(n * 6 * sizeof *ix), ix, GL_STATIC_DRAW);
    free(ix);
    g.index_quads = n;
    return 0;
}

void kick_gl_draw(const struct kick_vertex *v, size_t nquads)
{
    if (!nquads || ensure_index(nquads))
        return;
    const GLsizei st = sizeof *v;
    pBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(nquads * 4 * sizeof *v), v, GL_STREAM_DRAW);
    /* With a buffer bound, GL reads a "pointer" as an offset into it. */
    pVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, st, (const void *)offsetof(struct kick_vertex, x)); // NOLINT(performance-no-int-to-ptr)
    pVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, st, (const void *)offsetof(struct kick_vertex, u)); // NOLINT(performance-no-int-to-ptr)
    pVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, st, (const void *)offsetof(struct kick_vertex, hx)); // NOLINT(performance-no-int-to-ptr)
    pVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, st, (const void *)offsetof(struct kick_vertex, rgba)); // NOLINT(performance-no-int-to-ptr)
    glDrawElements(GL_TRIANGLES, (GLsizei)(nquads * 6), GL_UNSIGNED_SHORT, NULL);
}

void kick_gl_blend(int on)
{
    if (on)
        glEnable(GL_BLEND);
    else
        glDisable(GL_BLEND);
}

void kick_gl_clip(int x, int y, int w, int h)
{
    if (w <= 0 || h <= 0) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    glEnable(GL_SCISSOR_TEST);
    /* y down in our coordinates is GL's y up of the same rows. */
    glScissor(x, y, w, h);
}

void kick_gl_read(uint8_t *rgba)
{
    if (g.samples > 0) {
        pBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
        pBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fbo_res);
        pBlitFramebuffer(0, 0, g.w, g.h, 0, 0, g.w, g.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        pBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo_res);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* Row 0 of GL is our top row (see the projection in the vertex shader). */
    glReadPixels(0, 0, g.w, g.h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    if (g.samples > 0)
        pBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
}

void kick_gl_atlas_upload(int x, int y, int w, int h, const uint8_t *pixels)
{
    glBindTexture(GL_TEXTURE_2D, g.atlas);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, w, h, GL_RED, GL_UNSIGNED_BYTE, pixels);
}
