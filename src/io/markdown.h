/* markdown.h - a lesson's answer key (lessons/answers/<lesson>.md) as HTML
 * for its page.
 *
 * The answer keys use a small part of Markdown, and this is all of it:
 * headings (`#` to `###`, written one level below the page's own <h2>, so
 * `#` is <h3>), paragraphs (lines joined, a blank line between them), lists
 * of `- ` items, fenced code blocks (```), tables of `|` rows (a `|---|`
 * row under the first makes it the header), and inside text `code` spans,
 * **strong** and *emphasis*. HTML comments (`<!-- ... -->`, the key's
 * notes on where each number comes from) are left out. Everything else is
 * text: escaped as kick_html_text does, so no key can put markup or script
 * into a page (a link is written as its text).
 */
#ifndef KICK_IO_MARKDOWN_H
#define KICK_IO_MARKDOWN_H

#include <stdio.h>

/* Writes MD as HTML (see above). */
void kick_html_markdown(FILE *f, const char *md);

#endif
