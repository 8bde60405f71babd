/* render_gate.c - the renderer, loaded when first asked for (see render_gate.h). */
#include "cli/render_gate.h"

#include <stdio.h>
#include <string.h>

#include "kick_config.h"

#if KICK_RENDER_DLOPEN
#include <dlfcn.h>
#include <unistd.h>

/* The module's file name, beside the program. */
#define MODULE_NAME "kick-render.so"

static const struct kick_render_module *loaded;

const struct kick_render_module *kick_cli_renderer(char *err, size_t errlen)
{
    if (loaded)
        return loaded;
    char path[4096];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof path - sizeof MODULE_NAME - 1);
    if (n <= 0) {
        snprintf(err, errlen, "cannot find the program's folder (/proc/self/exe) to load %s",
                 MODULE_NAME);
        return NULL;
    }
    path[n] = '\0';
    char *slash = strrchr(path, '/');
    snprintf(slash ? slash + 1 : path, sizeof path - (size_t)(slash ? slash + 1 - path : 0), "%s",
             MODULE_NAME);
    /* RTLD_NOW: a module that does not match fails here, not mid-picture */
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(err, errlen, "the renderer %s could not be loaded (%s); rebuild kick (ninja -C "
                 "build)", path, dlerror());
        return NULL;
    }
    const struct kick_render_module *m = dlsym(h, KICK_RENDER_MODULE_SYMBOL);
    if (!m || m->size != sizeof *m || strcmp(m->version, KICK_VERSION) != 0) {
        snprintf(err, errlen, "%s is not this kick's renderer (version %s, this is %s); rebuild "
                 "kick (ninja -C build)", path, m ? m->version : "unknown", KICK_VERSION);
        dlclose(h);
        return NULL;
    }
    loaded = m; /* kept loaded until the program ends */
    return loaded;
}

#elif KICK_HAVE_RENDER

const struct kick_render_module *kick_cli_renderer(char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    return &kick_render_module_table;
}

#endif /* without a renderer, no command asks for it */

/* the module whose context is held, or NULL */
static const struct kick_render_module *holding;

void kick_cli_render_hold(const struct kick_render_module *R)
{
    char err[512];
    if (!holding && R && R->init(err, sizeof err) == 0)
        holding = R;
}

void kick_cli_render_release(void)
{
    if (holding)
        holding->shutdown();
    holding = NULL;
}

int kick_cli_figure_renderer(const struct kick_render_module **R, char *err, size_t errlen)
{
    *R = NULL;
#if KICK_HAVE_RENDER
    *R = kick_cli_renderer(err, errlen);
    if (!*R)
        return -1;
    kick_cli_render_hold(*R);
#else
    (void)err;
    (void)errlen;
#endif
    return 0;
}
