/* page_live.c - kick-live.js beside the lesson pages (page.h,
 * kick_page_write_live): the lesson pages' live panel loads it as
 * ../kick-live.js, a script, which a page opened from file:// may load
 * (docs/live.md). It is the WebAssembly build's (build/wasm/web/kick-live.js,
 * -Dlive=enabled), whose path meson puts into kick_config.h. */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/page.h"
#include "io/page_file.h"
#include "kick_config.h"

int kick_page_write_live_in(struct kick_commit *c, const char *out_root, char *err,
                            size_t errlen)
{
    const char *from = KICK_LIVE_BUNDLE;
    if (!from[0])
        return 0; /* built without -Dlive=enabled: the pages say their panel is off */
    char *bundle = kick_page_read_at(AT_FDCWD, from);
    if (!bundle)
        return 0; /* not built yet */
    int fd = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot open the output folder", out_root);
        free(bundle);
        return -1;
    }
    char *there = kick_page_read_at(fd, KICK_PAGE_LIVE_NAME);
    const int same = there && !strcmp(there, bundle);
    free(there);
    int rc = 0;
    if (same) {
        close(fd);
    } else {
        char shown[KICK_PATH_MAX];
        snprintf(shown, sizeof shown, "%s/%s", out_root, KICK_PAGE_LIVE_NAME);
        struct kick_page_file pf;
        rc = kick_page_file_begin_as(fd, KICK_PAGE_LIVE_NAME, shown, &pf, err, errlen);
        if (rc == 0) {
            fputs(bundle, pf.f);
            rc = kick_page_file_stage(&pf, c, "", err, errlen);
        }
    }
    free(bundle);
    return rc;
}

int kick_page_write_live(const char *out_root, char *err, size_t errlen)
{
    return kick_page_write_live_in(NULL, out_root, err, errlen);
}
