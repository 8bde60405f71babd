# io: every output path (paths.c), atomic output folders, the CSV and summary
# writers, the lesson page. May include lesson/ up to render/ and io/
# (tests/layers); io/paths.h is also used by render. (The PNG and video
# writers are media/'s.)

# The lesson page's style, controls and script (assets/page/), compiled in
# as text so a page needs nothing of the source tree.
page_assets = custom_target('page_assets',
  input : files('embed_text.py', '../../assets/page/page.css',
                '../../assets/page/player.html', '../../assets/page/page.js'),
  output : 'page_assets.c',
  command : [import('python').find_installation(), '@INPUT0@', '@OUTPUT@',
             'kick_page_css=@INPUT1@', 'kick_page_player_html=@INPUT2@',
             'kick_page_js=@INPUT3@'])

core_src += files('digest.c', 'fastfmt.c', 'html.c', 'markdown.c', 'outdir.c', 'page.c', 'page_file.c',
                  'page_index.c', 'paths.c', 'results.c', 'sweep_files.c')
core_src += page_assets
