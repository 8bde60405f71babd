/* digest.c - SHA-256 through nettle; see digest.h. */
#include "io/digest.h"

#include <errno.h>
#include <nettle/sha2.h>
#include <stdio.h>
#include <string.h>

static void to_hex(const unsigned char *d, char *hex)
{
    static const char digits[] = "0123456789abcdef";
    for (size_t i = 0; i < SHA256_DIGEST_SIZE; i++) {
        hex[2 * i] = digits[d[i] >> 4];
        hex[2 * i + 1] = digits[d[i] & 15];
    }
    hex[2 * SHA256_DIGEST_SIZE] = '\0';
}

void kick_sha256_hex(const void *data, size_t n, char hex[KICK_SHA256_HEX])
{
    struct sha256_ctx c;
    unsigned char d[SHA256_DIGEST_SIZE];
    sha256_init(&c);
    sha256_update(&c, n, data);
    sha256_digest(&c, sizeof d, d);
    to_hex(d, hex);
}

int kick_sha256_file(const char *path, char hex[KICK_SHA256_HEX], char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot read it to record its SHA-256: %s", path,
                 strerror(errno));
        return -1;
    }
    struct sha256_ctx c;
    unsigned char buf[65536], d[SHA256_DIGEST_SIZE];
    sha256_init(&c);
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        sha256_update(&c, n, buf);
    const int bad = ferror(f);
    fclose(f);
    if (bad) {
        snprintf(err, errlen, "%s: read error while taking its SHA-256", path);
        return -1;
    }
    sha256_digest(&c, sizeof d, d);
    to_hex(d, hex);
    return 0;
}
