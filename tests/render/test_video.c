#define _XOPEN_SOURCE 700 /* nftw */
/* test_video.c - slide.mp4, slide.webm and slide.gif, decoded again.
 *
 * A short synthetic walk is rendered at 640x360 with the slide as PNG frames
 * and as the three videos in one run. Each video is opened with libavformat
 * and decoded with libavcodec: its codec, pixel format, size and frame count
 * are what the lesson asked for, the MP4's index comes before its data, and
 * a decoded frame matches the PNG frame of the same instant within what the
 * codec loses (tolerances at each check). Then: an interrupted or
 * abandoned video leaves the previous file, and bad settings are refused.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <ftw.h>
#include <math.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>

#include "media/png.h"
#include "media/video.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"
#include "render/render.h"
#include "synth.h"

#define W 640
#define H 360
#define FPS 30

static char *g_dir;        /* the run's folder, written once for the group */
static size_t g_frames;    /* slide frames the run wrote */
static struct kick_params g_params;
static struct kick_trajectory g_tr;

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *f)
{
    (void)st;
    (void)flag;
    (void)f;
    return remove(path);
}

static char *make_tmp(void)
{
    char *d = strdup("/tmp/kick-video-test-XXXXXX");
    return mkdtemp(d) ? d : NULL;
}

static size_t count_files(const char *dir, const char *prefix)
{
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c '^%s' > '%s.count'", dir, prefix, dir);
    if (system(cmd) < 0)
        return (size_t)-1;
    snprintf(cmd, sizeof cmd, "%s.count", dir);
    FILE *f = fopen(cmd, "r");
    size_t n = (size_t)-1;
    if (f && fscanf(f, "%zu", &n) != 1)
        n = (size_t)-1;
    if (f)
        fclose(f);
    unlink(cmd);
    return n;
}

static int group_setup(void **state)
{
    (void)state;
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    synth_params(&g_params, W, H, FPS, 1);
    g_params.render.pictures = KICK_PIC_SLIDE | KICK_PIC_MP4 | KICK_PIC_WEBM | KICK_PIC_GIF;
    g_params.render.gif_width = 0;
    g_params.render.gif_fps = 15;
    if (synth_walk(&g_tr, &g_params, &(struct synth_opts){3, 0.36, 0, 0}))
        return -1;
    g_dir = make_tmp();
    const struct kick_render_run_input in = {"walk", &g_params, &g_tr, NULL};
    if (!g_dir || kick_render_run("Video", &in, g_dir, NULL, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    char slide[1100];
    snprintf(slide, sizeof slide, "%s/slide", g_dir);
    g_frames = count_files(slide, "frame_");
    return g_frames > 0 && g_frames != (size_t)-1 ? 0 : -1;
}

static int group_teardown(void **state)
{
    (void)state;
    if (g_dir)
        nftw(g_dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(g_dir);
    synth_free(&g_tr);
    kick_render_shutdown();
    return 0;
}

/* What a video file holds, decoded. */
struct decoded {
    enum AVCodecID codec;
    enum AVPixelFormat pix_fmt; /* of the stream */
    int w, h;
    size_t frames;              /* decoded */
    uint8_t *rgb;               /* frame `want` as RGB24, w*h*3 */
};

/* Decodes PATH entirely, keeping frame WANT as RGB (BT.709 limited range
 * back to full-range RGB for yuv420p, the palette for GIF). */
static int decode(const char *path, size_t want, struct decoded *d)
{
    memset(d, 0, sizeof *d);
    AVFormatContext *fc = NULL;
    if (avformat_open_input(&fc, path, NULL, NULL) < 0)
        return -1;
    if (avformat_find_stream_info(fc, NULL) < 0 || fc->nb_streams != 1)
        return -1;
    AVCodecParameters *par = fc->streams[0]->codecpar;
    d->codec = par->codec_id;
    d->pix_fmt = par->format;
    d->w = par->width;
    d->h = par->height;
    const AVCodec *codec = avcodec_find_decoder(par->codec_id);
    AVCodecContext *cc = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(cc, par);
    if (avcodec_open2(cc, codec, NULL) < 0)
        return -1;
    AVPacket *pkt = av_packet_alloc();
    AVFrame *fr = av_frame_alloc();
    int eof = 0;
    while (!eof) {
        int rc = av_read_frame(fc, pkt);
        if (rc < 0) {
            eof = 1;
            avcodec_send_packet(cc, NULL);
        } else {
            avcodec_send_packet(cc, pkt);
            av_packet_unref(pkt);
        }
        while (avcodec_receive_frame(cc, fr) == 0) {
            if (d->frames == want) {
                d->rgb = malloc((size_t)3 * fr->width * fr->height);
                struct SwsContext *s =
                    sws_getContext(fr->width, fr->height, fr->format, fr->width, fr->height,
                                   AV_PIX_FMT_RGB24, SWS_BILINEAR | SWS_ACCURATE_RND |
                                   SWS_FULL_CHR_H_INT, NULL, NULL, NULL);
                if (fr->format == AV_PIX_FMT_YUV420P) {
                    const int *bt709 = sws_getCoefficients(SWS_CS_ITU709);
                    sws_setColorspaceDetails(s, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
                }
                uint8_t *dst[4] = {d->rgb, NULL, NULL, NULL};
                int ds[4] = {3 * fr->width, 0, 0, 0};
                sws_scale(s, (const uint8_t *const *)fr->data, fr->linesize, 0, fr->height, dst,
                          ds);
                sws_freeContext(s);
            }
            d->frames++;
        }
    }
    av_frame_free(&fr);
    av_packet_free(&pkt);
    avcodec_free_context(&cc);
    avformat_close_input(&fc);
    return 0;
}

static uint8_t *png_frame(size_t k, int *w, int *h)
{
    char path[1200], err[512];
    snprintf(path, sizeof path, "%s/slide/frame_%05zu.png", g_dir, k + 1);
    uint8_t *rgb = NULL;
    if (kick_png_read(path, &rgb, w, h, err, sizeof err))
        return NULL;
    return rgb;
}

/* Mean |a - b| over channels of the rectangle x0..x1, y0..y1 (both w wide). */
static double mean_abs(const uint8_t *a, const uint8_t *b, int w, int x0, int y0, int x1, int y1)
{
    double s = 0;
    size_t n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            for (int c = 0; c < 3; c++, n++)
                s += abs((int)a[((size_t)y * w + x) * 3 + c] - (int)b[((size_t)y * w + x) * 3 + c]);
    return s / (double)n;
}

static void check_yuv_video(const char *name, enum AVCodecID codec)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", g_dir, name);
    size_t k = g_frames / 2; /* mid-walk: legs, curves and text all on it */
    struct decoded d;
    assert_int_equal(decode(path, k, &d), 0);
    assert_int_equal(d.codec, codec);
    assert_int_equal(d.pix_fmt, AV_PIX_FMT_YUV420P);
    assert_int_equal(d.w, W);
    assert_int_equal(d.h, H);
    assert_int_equal(d.frames, g_frames); /* every frame of the slide, the hold included */
    assert_non_null(d.rgb);
    int pw, ph;
    uint8_t *png = png_frame(k, &pw, &ph);
    assert_non_null(png);
    assert_int_equal(pw, W);
    /* Whole frame: lossy, but on flat pictures a mean of about a level in
     * 255 (measured 1.1 for H.264 at ultrafast, crf 30, and 0.9 for VP9 at crf 32); twice
     * that allows for encoder versions. BT.601 colours read as BT.709 or a
     * frame from another instant is well above it. */
    double whole = mean_abs(png, d.rgb, W, 0, 0, W, H);
    /* The title bar's left part, text on white: edges where chroma
     * subsampling and quantisation lose most. */
    double title = mean_abs(png, d.rgb, W, 0, 0, W / 2, H / 14);
    print_message("%s: mean |error| %.2f levels over the frame, %.2f on the title\n", name,
                  whole, title);
    assert_true(whole < 2.0);
    assert_true(title < 1.5); /* measured 0.40 and 0.12 */
    /* The same check against another instant must fail: the test can tell. */
    uint8_t *other = png_frame(2, &pw, &ph);
    assert_non_null(other);
    assert_true(mean_abs(other, d.rgb, W, 0, 0, W, H) > whole);
    free(other);
    free(png);
    free(d.rgb);
}

static void mp4_is_h264_yuv420p_with_every_frame_and_the_pixels(void **state)
{
    (void)state;
    check_yuv_video("slide.mp4", AV_CODEC_ID_H264);
}

static void webm_is_vp9_yuv420p_with_every_frame_and_the_pixels(void **state)
{
    (void)state;
    check_yuv_video("slide.webm", AV_CODEC_ID_VP9);
}

/* The top-level boxes of an MP4: moov must come before mdat, so players
 * start before the whole file has arrived (+faststart). */
static void mp4_has_its_index_before_its_data(void **state)
{
    (void)state;
    char path[1200];
    snprintf(path, sizeof path, "%s/slide.mp4", g_dir);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    long moov = -1, mdat = -1, at = 0;
    uint8_t h[8];
    while (fread(h, 1, 8, f) == 8) {
        uint64_t size = (uint32_t)h[0] << 24 | (uint32_t)h[1] << 16 | (uint32_t)h[2] << 8 | h[3];
        if (size == 1) {
            uint8_t big[8];
            assert_int_equal(fread(big, 1, 8, f), 8);
            size = 0;
            for (int i = 0; i < 8; i++)
                size = size << 8 | big[i];
        }
        if (!memcmp(h + 4, "moov", 4) && moov < 0)
            moov = at;
        if (!memcmp(h + 4, "mdat", 4) && mdat < 0)
            mdat = at;
        assert_true(size >= 8);
        at += (long)size;
        assert_int_equal(fseek(f, at, SEEK_SET), 0);
    }
    fclose(f);
    assert_true(moov >= 0);
    assert_true(mdat >= 0);
    assert_true(moov < mdat);
}

/* Half size, 15 of the 30 frames a second, one palette that keeps the
 * slide's flat colours exactly. */
static void gif_is_half_size_at_15_fps_and_keeps_flat_colours(void **state)
{
    (void)state;
    char path[1200];
    snprintf(path, sizeof path, "%s/slide.gif", g_dir);
    size_t j = g_frames / 4; /* GIF frame j shows slide frame 2j */
    struct decoded d;
    assert_int_equal(decode(path, j, &d), 0);
    assert_int_equal(d.codec, AV_CODEC_ID_GIF);
    assert_int_equal(d.w, W / 2);
    assert_int_equal(d.h, H / 2);
    assert_int_equal(d.frames, (g_frames + 1) / 2);
    assert_non_null(d.rgb);
    int pw, ph;
    uint8_t *png = png_frame(2 * j, &pw, &ph);
    assert_non_null(png);
    /* the PNG frame averaged over 2x2 blocks: what the GIF was scaled to */
    uint8_t *half = malloc((size_t)3 * (W / 2) * (H / 2));
    for (int y = 0; y < H / 2; y++)
        for (int x = 0; x < W / 2; x++)
            for (int c = 0; c < 3; c++) {
                int s = 0;
                for (int dy = 0; dy < 2; dy++)
                    for (int dx = 0; dx < 2; dx++)
                        s += png[((size_t)(2 * y + dy) * W + 2 * x + dx) * 3 + c];
                half[((size_t)y * (W / 2) + x) * 3 + c] = (uint8_t)((s + 2) / 4);
            }
    /* 256 colours for the blends the scaling made: measured 0.06 levels;
     * a palette that shifted the flat colours would be a level or more */
    double whole = mean_abs(half, d.rgb, W / 2, 0, 0, W / 2, H / 2);
    print_message("slide.gif: mean |error| %.2f levels against the 2x2 average\n", whole);
    assert_true(whole < 0.5);
    /* the top-left corner is the slide's background, kept exactly */
    assert_memory_equal(half, d.rgb, 3);
    free(half);
    free(png);
    free(d.rgb);
}

/* A video abandoned half-way (an error, Ctrl-C) leaves the file it would
 * have replaced, and no temporary file. */
static void an_abandoned_video_keeps_the_previous_file(void **state)
{
    (void)state;
    char *dir = make_tmp();
    assert_non_null(dir);
    char path[1200], err[512];
    snprintf(path, sizeof path, "%s/slide.mp4", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("the previous video", f);
    fclose(f);
    const struct kick_video_spec spec = {.width = 64, .height = 36, .fps = 30, .gif_width = 0,
                                         .gif_fps = 15};
    struct kick_video *v = kick_video_open(dir, "slide", KICK_VIDEO_MP4, &spec, err, sizeof err);
    assert_non_null(v);
    uint8_t px[64 * 36 * 4];
    memset(px, 200, sizeof px);
    assert_int_equal(kick_video_add(v, px, 4, 64 * 4, 3, err, sizeof err), 0);
    assert_int_equal(count_files(dir, "\\.slide\\.mp4\\.tmp"), 1); /* being written aside */
    kick_video_abort(v);
    char buf[64] = "";
    f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(buf, sizeof buf, f));
    fclose(f);
    assert_string_equal(buf, "the previous video");
    assert_int_equal(count_files(dir, "\\.slide"), 0);

    /* finished, it replaces the file */
    v = kick_video_open(dir, "slide", KICK_VIDEO_MP4, &spec, err, sizeof err);
    assert_non_null(v);
    assert_int_equal(kick_video_add(v, px, 4, 64 * 4, 3, err, sizeof err), 0);
    assert_int_equal(kick_video_frames(v), 3);
    assert_int_equal(kick_video_finish(v, err, sizeof err), 0);
    struct decoded d;
    assert_int_equal(decode(path, 0, &d), 0);
    assert_int_equal(d.frames, 3);
    free(d.rgb);
    assert_int_equal(count_files(dir, "\\.slide"), 0);
    nftw(dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(dir);
}

/* An interrupted render (the stop flag between frames) writes no video. */
static void an_interrupted_render_keeps_the_previous_lesson_video(void **state)
{
    (void)state;
    char *dir = make_tmp();
    assert_non_null(dir);
    char path[1200], err[512];
    snprintf(path, sizeof path, "%s/slide.gif", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("old", f);
    fclose(f);
    struct kick_params p = g_params;
    p.render.pictures = KICK_PIC_GIF;
    const struct kick_render_run_input in = {"walk", &p, &g_tr, NULL};
    volatile sig_atomic_t stop = 1;
    const struct kick_render_status st = {&stop, 0};
    assert_int_equal(kick_render_lesson("Stop", &in, 1, NULL, dir, &st, err, sizeof err), 1);
    struct stat s;
    assert_int_equal(stat(path, &s), 0);
    assert_int_equal(s.st_size, 3);
    assert_int_equal(count_files(dir, "\\.slide"), 0);
    nftw(dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(dir);
}

/* The settings a video cannot have are refused before anything runs. */
static void bad_video_settings_are_refused_with_the_fix(void **state)
{
    (void)state;
    char err[512];
    struct kick_params p;
    kick_params_default(&p);
    assert_int_equal(kick_params_set(&p, "render", "pictures", "slide gif", err, sizeof err), 0);
    p.render.gif_width = 4000;
    assert_int_equal(kick_params_validate(&p, err, sizeof err), -1);
    assert_non_null(strstr(err, "render.gif_width = 4000 px"));
    assert_non_null(strstr(err, "16..1920 px"));
    p.render.gif_width = 8;
    assert_int_equal(kick_params_validate(&p, err, sizeof err), -1);
    p.render.gif_width = 480;
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);

    kick_params_default(&p);
    p.render.width = 1001;
    assert_int_equal(kick_params_validate(&p, err, sizeof err), -1);
    assert_non_null(strstr(err, "mp4 and webm need an even width and height"));
    assert_non_null(strstr(err, "use 1002 x 1080"));
    p.render.pictures = KICK_PIC_SLIDE; /* odd sizes are fine for PNG */
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);

    /* and through a lesson file, as FILE:LINE */
    char *dir = make_tmp();
    assert_non_null(dir);
    char path[1200];
    snprintf(path, sizeof path, "%s/gif.lesson", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("[render]\npictures = gif\ngif_width = 2000\n[run walk]\n", f);
    fclose(f);
    struct kick_lesson L;
    struct kick_diags dg = {0};
    assert_int_not_equal(kick_lesson_load(path, &L, &dg), 0);
    char *text = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&text, &len);
    kick_diags_print(&dg, m);
    fclose(m);
    print_message("%s", text);
    char want[1600];
    snprintf(want, sizeof want, "%s:4:", path);
    assert_non_null(strstr(text, want));
    assert_non_null(strstr(text, "render.gif_width = 2000 px"));
    free(text);
    kick_diags_free(&dg);
    kick_lesson_free(&L);

    /* the first run, whose own pictures are PNG only, at an odd size, where
     * the lesson's side-by-side (drawn at that run's size) is an MP4; a
     * later run at that size draws only PNG frames and sets nothing of it */
    f = fopen(path, "w");
    assert_non_null(f);
    fputs("[render]\npictures = slide mp4\n[run a]\nrender.width = 1001\n"
          "render.pictures = slide\n[run b]\nrender.width = 1001\n[run c]\n"
          "render.width = 1001\nrender.pictures = slide\n", f);
    fclose(f);
    memset(&dg, 0, sizeof dg);
    assert_int_not_equal(kick_lesson_load(path, &L, &dg), 0);
    m = open_memstream(&text, &len);
    kick_diags_print(&dg, m);
    fclose(m);
    print_message("%s", text);
    snprintf(want, sizeof want, "%s:3: run `a` (the lesson's side-by-side, drawn at its settings "
                                "in [render] pictures): render.width x render.height = 1001 x 1080 "
                                "px: mp4 and webm need an even width", path);
    assert_non_null(strstr(text, want));
    assert_non_null(strstr(text, "use 1002 x 1080"));
    snprintf(want, sizeof want, "%s:6: run `b`: render.width x render.height = 1001 x 1080 px: "
                                "mp4 and webm need an even width", path);
    assert_non_null(strstr(text, want)); /* b makes the MP4 itself: the run's own check */
    assert_null(strstr(text, ":6: run `b` (the lesson's side-by-side"));
    assert_null(strstr(text, "run `c`"));
    free(text);
    kick_diags_free(&dg);
    kick_lesson_free(&L);
    nftw(dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    free(dir);
}

/* The MP4 and WebM frame: BT.709 limited range as the files are tagged,
 * each pixel's Y', each 2x2 block's chroma from its mean colour. The
 * expected values are the textbook BT.709 8-bit codes of white, black and
 * the primaries (BT.601's would give red Y' 81, Cb 90); the last block is
 * red, blue above red, red, whose mean (191.25, 0, 63.75) has Cb 136.75, Cr
 * 209.43: a chroma from one row, one column or one pixel of the block
 * would be another. Rows are apart by more than their pixels, in the source
 * and in each plane; RGB and RGBA give the same planes, and a wide frame
 * takes the vectorised loop over whole rows. */
static void video_frames_are_bt709_limited_range_with_2x2_chroma(void **state)
{
    (void)state;
    enum { BW = 64, BH = 4, PAD = 8 };
    static const uint8_t colour[6][3] = {{255, 255, 255}, {0, 0, 0},   {255, 0, 0},
                                         {0, 255, 0},     {0, 0, 255}, {0, 0, 0}};
    static const uint8_t want[6][3] = {{235, 128, 128}, {16, 128, 128}, {63, 102, 240},
                                       {173, 42, 26},   {32, 240, 118}, {0, 137, 209}};
    for (int ch = 3; ch <= 4; ch++) {
        const size_t stride = (size_t)BW * ch + PAD;
        uint8_t px[BH * (BW * 4 + PAD)];
        memset(px, 0x55, sizeof px); /* the alpha byte and the padding must not matter */
        for (int y = 0; y < BH; y++)
            for (int x = 0; x < BW; x++) {
                int block = (x / 2) % 6;
                const uint8_t *c = colour[block];
                if (block == 5) /* red, blue above red, red */
                    c = y % 2 == 0 && x % 2 == 1 ? colour[4] : colour[2];
                memcpy(px + (size_t)y * stride + (size_t)x * ch, c, 3);
            }
        uint8_t yp[BH][BW + PAD], up[BH / 2][BW / 2 + PAD], vp[BH / 2][BW / 2 + PAD];
        uint8_t *planes[3] = {&yp[0][0], &up[0][0], &vp[0][0]};
        const int linesize[3] = {BW + PAD, BW / 2 + PAD, BW / 2 + PAD};
        kick_video_yuv420(px, ch, stride, BW, BH, planes, linesize);
        for (int by = 0; by < BH / 2; by++)
            for (int bx = 0; bx < BW / 2; bx++) {
                const int block = bx % 6;
                for (int k = 0; k < 4; k++) {
                    const int red_or_blue = k == 1 ? 32 : 63; /* the top right one is blue */
                    assert_int_equal(yp[2 * by + k / 2][2 * bx + k % 2],
                                     block == 5 ? red_or_blue : want[block][0]);
                }
                assert_int_equal(up[by][bx], want[block][1]);
                assert_int_equal(vp[by][bx], want[block][2]);
            }
    }
    /* Random colours, random alpha: RGBA (read as whole words) gives the
     * same planes as RGB (read byte by byte), to the last code. */
    enum { RW = 256, RH = 6 };
    static uint8_t rgb[RH][RW * 3], rgba[RH][RW * 4];
    static uint8_t planes3[3][RH * RW], planes4[3][RH * RW];
    uint32_t seed = 12345;
    for (int y = 0; y < RH; y++)
        for (int x = 0; x < RW; x++)
            for (int c = 0; c < 4; c++) {
                seed = seed * 1664525u + 1013904223u;
                const uint8_t byte = (uint8_t)(seed >> 24);
                rgba[y][4 * x + c] = byte;
                if (c < 3)
                    rgb[y][3 * x + c] = byte;
            }
    const int ls[3] = {RW, RW / 2, RW / 2};
    uint8_t *p3[3] = {planes3[0], planes3[1], planes3[2]};
    uint8_t *p4[3] = {planes4[0], planes4[1], planes4[2]};
    kick_video_yuv420(&rgb[0][0], 3, RW * 3, RW, RH, p3, ls);
    kick_video_yuv420(&rgba[0][0], 4, RW * 4, RW, RH, p4, ls);
    assert_memory_equal(planes3[0], planes4[0], RW * RH);
    assert_memory_equal(planes3[1], planes4[1], RW / 2 * RH / 2);
    assert_memory_equal(planes3[2], planes4[2], RW / 2 * RH / 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(video_frames_are_bt709_limited_range_with_2x2_chroma),
        cmocka_unit_test(mp4_is_h264_yuv420p_with_every_frame_and_the_pixels),
        cmocka_unit_test(webm_is_vp9_yuv420p_with_every_frame_and_the_pixels),
        cmocka_unit_test(mp4_has_its_index_before_its_data),
        cmocka_unit_test(gif_is_half_size_at_15_fps_and_keeps_flat_colours),
        cmocka_unit_test(an_abandoned_video_keeps_the_previous_file),
        cmocka_unit_test(an_interrupted_render_keeps_the_previous_lesson_video),
        cmocka_unit_test(bad_video_settings_are_refused_with_the_fix),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
