/* ini.h - kick's INI reader: the lines of a lesson file as section headers
 * and `key = value` pairs, one reader for both builds (native and wasm32).
 *
 * Lesson files were read by libinih until the web build needed a reader
 * too, and libinih's source is not among the Debian sources the web build
 * can fetch (notes/web.md). Two readers (libinih natively, another in the
 * browser) would let a lesson mean one thing on the command line and
 * another on its page, so kick reads its dialect itself, in both builds:
 * libinih's dialect as Debian builds release 55 (its defaults), unchanged,
 * so no lesson file reads differently and every message stays the same.
 * The rules, for a line without its leading and trailing white space:
 * - empty, or `;` or `#` first: nothing (a comment); a UTF-8 byte-order
 *   mark opening line 1 is skipped;
 * - an indented line after a key (and not a comment): more of that key's
 *   value, handed to the handler under that key's name, whole (a ` ;` in
 *   it is text, not a comment);
 * - `[`: a section header, which ends at the first `]`; a line where no
 *   `]` comes before a comment is an error;
 * - otherwise `name = value` or `name : value`, split at the first `=` or
 *   `:` (the name without the white space around it may be empty); one
 *   without either before a comment is an error.
 * In a key's line `;` after white space starts a comment that runs to the
 * end of the line. A line is what the reader hands over in one call,
 * at most KICK_INI_LINE - 1 bytes: parse.c reports longer lines itself.
 */
#ifndef KICK_LESSON_INI_H
#define KICK_LESSON_INI_H

#include <stddef.h>

#define KICK_INI_LINE 200 /* bytes of a line's buffer, with its "\n" and NUL */

/* Fills LINE (SIZE bytes) with the next line, NUL-terminated, as fgets
 * does; NULL at the end of the input. */
typedef char *(*kick_ini_reader)(char *line, int size, void *stream);

/* Called for each key and each continuation line of one, with the name of
 * the section it is under ("" before any). Returns 0 to mark the line as
 * an error (reading goes on), anything else when it is fine. */
typedef int (*kick_ini_handler)(void *user, const char *section, const char *name,
                                const char *value);

/* Reads every line from READER, calling HANDLER for each key. Returns 0,
 * or the number of the first line that was an error (counting from 1). */
int kick_ini_parse(kick_ini_reader reader, void *stream, kick_ini_handler handler,
                   void *user);

/* The same with lines of up to LINE_SIZE - 1 bytes handed to READER's
 * buffer (KICK_INI_LINE above: libinih's). The lesson reader takes more
 * bytes, so that its limit is one of characters (parse.c). Returns -1 when
 * the buffers cannot be had. */
int kick_ini_parse_lines(kick_ini_reader reader, void *stream, kick_ini_handler handler,
                         void *user, size_t line_size);

#endif
