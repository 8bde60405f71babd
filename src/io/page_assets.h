/* page_assets.h - the lesson page's style, player controls and script,
 * assets/page/page.css, player.html and page.js, compiled in as text
 * (page_assets.c is generated from them by src/io/embed_text.py at build
 * time), so a page is complete without kick's source tree. */
#ifndef KICK_IO_PAGE_ASSETS_H
#define KICK_IO_PAGE_ASSETS_H

extern const char kick_page_css[];         /* assets/page/page.css */
extern const char kick_page_player_html[]; /* assets/page/player.html */
extern const char kick_page_js[];          /* assets/page/page.js */
extern const char kick_page_live_js[];     /* assets/page/live.js: the live panel */

#endif
