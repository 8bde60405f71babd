/* lesson_file.h - a lesson file read from disk.
 *
 * The parser (lesson/lesson.h) takes a lesson as text and opens no file,
 * so that the same core reads a lesson in the browser; this reads the file
 * (at most KICK_LESSON_MAX_BYTES, a text file) and hands its bytes to
 * kick_lesson_load_text_with under the file's path, which names it in
 * every message and gives the lesson its stem. A file that cannot be read
 * gets one message `PATH: ...` that says why and what to do.
 */
#ifndef KICK_IO_LESSON_FILE_H
#define KICK_IO_LESSON_FILE_H

#include "lesson/lesson.h"

/* Reads and validates PATH. Returns 0 and fills *out when the lesson is
 * good; otherwise returns the number of errors, all added to *diags (may
 * be NULL), and *out is left empty (safe to free). Same as
 * kick_lesson_load_with with NULL options. */
int kick_lesson_load(const char *path, struct kick_lesson *out, struct kick_diags *diags);

/* kick_lesson_load with options (lesson.h: struct kick_load_options). */
int kick_lesson_load_with(const char *path, const struct kick_load_options *o,
                          struct kick_lesson *out, struct kick_diags *diags);

#endif
