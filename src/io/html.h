/* html.h - text from lesson files made safe for a web page.
 *
 * Everything kick writes into a page from a lesson file (its title, goal,
 * questions, notes) or from a run (its reason, file names) goes through one
 * of these writers, so no lesson can inject markup or script: in HTML text
 * and attribute values the five characters & < > " ' become entities; in a
 * JSON string inside <script type="application/json"> the characters that
 * could end the script element or start a comment (<, >, &) become \u
 * escapes, as do ' (harmless, but uniform), the line separators U+2028 and
 * U+2029 and every control character.
 */
#ifndef KICK_IO_HTML_H
#define KICK_IO_HTML_H

#include <stddef.h>
#include <stdio.h>

/* Writes S as HTML text, safe both between tags and inside a quoted
 * attribute value. Control characters other than tab and newline become
 * U+FFFD: they have no place in a page. */
void kick_html_text(FILE *f, const char *s);

/* The same for the N bytes at S (a part of a longer text). */
void kick_html_text_n(FILE *f, const char *s, size_t n);

/* Writes S as a quoted JSON string (the quotes included). */
void kick_json_string(FILE *f, const char *s);

/* Writes a lesson's free text (continuation lines joined with "\n") as
 * HTML: lines that start a new item (`Q1.`, `1.`, `- `) or follow an empty
 * line begin a new paragraph, other lines continue the one before (they
 * were wrapped by hand in the lesson file); `word` becomes <code>word</code>.
 * Every paragraph is <p>...</p>, except that when two or more paragraphs
 * start with `Q<n>.` the text is written as an ordered list of them.
 * All text is escaped as kick_html_text does. */
void kick_html_prose(FILE *f, const char *s);

/* Replaces, in place, the entities kick_html_text writes by their
 * characters (the inverse of kick_html_text for text it wrote; other
 * entities stay as they are). Returns S. */
char *kick_html_unescape(char *s);

#endif
