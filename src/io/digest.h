/* digest.h - the SHA-256 of bytes, so summary.txt can say which lesson
 * text a run was made from: of the bytes the lesson was parsed from
 * (struct kick_lesson's text), never of a second read of its path
 * (nettle's implementation, Debian's libnettle). */
#ifndef KICK_DIGEST_H
#define KICK_DIGEST_H

#include <stddef.h>

#define KICK_SHA256_HEX 65 /* 64 lowercase hex digits and the NUL */

/* The SHA-256 of N bytes at DATA as hex into hex. */
void kick_sha256_hex(const void *data, size_t n, char hex[KICK_SHA256_HEX]);

#endif
