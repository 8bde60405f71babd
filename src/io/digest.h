/* digest.h - the SHA-256 of a file, so summary.txt can say which lesson
 * text a run was made from (nettle's implementation, Debian's libnettle). */
#ifndef KICK_DIGEST_H
#define KICK_DIGEST_H

#include <stddef.h>

#define KICK_SHA256_HEX 65 /* 64 lowercase hex digits and the NUL */

/* The SHA-256 of N bytes at DATA as hex into hex. */
void kick_sha256_hex(const void *data, size_t n, char hex[KICK_SHA256_HEX]);

/* The SHA-256 of the file at PATH as hex. Returns 0, or -1 with a message. */
int kick_sha256_file(const char *path, char hex[KICK_SHA256_HEX], char *err, size_t errlen);

#endif
