# io: the files: every output path (paths.c), atomic output folders, the
# CSV and summary writers, the lesson page (and its digest of the lesson
# file). Its own library, kickio, above the core (model/ to analysis/),
# which opens no file: io/ may include the core and itself (tests/layers);
# render/ may include io/paths.h. (The PNG and video writers are media/'s.)

# The lesson page's style, controls and script (assets/page/), compiled in
# as text so a page needs nothing of the source tree.
page_assets = custom_target('page_assets',
  input : files('embed_text.py', '../../assets/page/page.css',
                '../../assets/page/player.html', '../../assets/page/page.js',
                '../../assets/page/live.js'),
  output : 'page_assets.c',
  command : [import('python').find_installation(), '@INPUT0@', '@OUTPUT@',
             'kick_page_css=@INPUT1@', 'kick_page_player_html=@INPUT2@',
             'kick_page_js=@INPUT3@', 'kick_page_live_js=@INPUT4@'])

io_src = files('commit.c', 'digest.c', 'fastfmt.c', 'html.c', 'lesson_file.c', 'markdown.c', 'outdir.c', 'page.c', 'page_file.c', 'page_read.c',
                  'page_index.c', 'page_live.c', 'paths.c', 'results.c', 'sweep_files.c')
io_src += page_assets
