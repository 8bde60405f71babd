/* video.c - MP4, WebM and GIF files from frames in memory (see video.h). */
#include "media/video.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>

#include "media/clones.h"

#define VIDEO_PATH_MAX 4096
#define N_FORMATS 3
#define GIF_EXACT_MAX 128    /* palette entries kept for a flat colour exactly */
#define GIF_CACHE_BITS 16    /* colour -> palette index cache, direct mapped */

/* Constant-quality settings, chosen on the slides (flat colours, thin
 * anti-aliased lines and text): at these a 1080p frame's mean error is
 * about one level in 255, and the file is about 10 MB a minute.
 * x264's ultrafast at crf 30 matches veryfast at crf 23 in quality (lesson
 * 4's side-by-side: PSNR 45.8 against 45.7 dB) in 40 % of the encoder's
 * time (1.9 against 4.7 s of CPU for its 381 frames), for files 1.9 times
 * the size (2.4 against 1.2 MB); the encoder was the largest part of a
 * lesson's rendering. */
#define X264_PRESET "ultrafast"
#define X264_TUNE "animation"  /* flat areas and sharp edges, as in cartoons */
#define X264_CRF "30"
#define VP9_CRF 32
#define VP9_CPU_USED 8         /* libvpx's fastest: realtime speed */
#define KEYFRAME_SECONDS 2     /* a seek or a frame step decodes at most this much */

/* One output file. */
struct out {
    enum kick_video_format fmt;   /* which file */
    AVFormatContext *oc;          /* its muxer (owns the AVIOContext once opened) */
    AVCodecContext *cc;           /* its encoder */
    AVStream *st;                 /* its only stream */
    AVPacket *pkt;                /* packets from the encoder, reused */
    int64_t next_pts;             /* in cc->time_base: frames sent so far */
    int header_written;           /* avformat_write_header succeeded */
    char tmp[VIDEO_PATH_MAX];     /* the file being written */
    char final[VIDEO_PATH_MAX];   /* its name once complete */
};

/* The GIF's colour mapping, made from its first frame. */
struct gif_state {
    int w, h;                     /* px of the GIF */
    struct SwsContext *sws;       /* source RGBA/RGB -> RGB24 at w x h */
    int sws_channels;             /* the source layout sws was made for, 0: none yet */
    uint8_t *rgb;                 /* the scaled frame, 3*w*h bytes */
    AVFrame *pal8;                /* indices and palette handed to the encoder */
    uint32_t palette[256];        /* 0xAARRGGBB, alpha 255 */
    int n_palette;                /* entries in use, 0 until the first frame */
    uint32_t cache_key[1u << GIF_CACHE_BITS]; /* colour | 1 << 24, 0: empty */
    uint8_t cache_idx[1u << GIF_CACHE_BITS];  /* its nearest palette entry */
    double step;                  /* source frames per GIF frame, >= 1 */
    int64_t next;                 /* the next GIF frame to emit */
};

struct kick_video {
    struct kick_video_spec spec; /* as opened */
    struct out out[N_FORMATS];   /* the files, n_out of them */
    int n_out;
    AVFrame *yuv;                /* the converted frame, sent to mp4 and webm */
    struct gif_state *gif;       /* NULL: no GIF */
    size_t frames;               /* frames added, repeats included */
    int have_last;               /* yuv / gif->rgb hold the last frame added */
};

const char *kick_video_ext(enum kick_video_format f)
{
    switch (f) {
    case KICK_VIDEO_MP4: return "mp4";
    case KICK_VIDEO_WEBM: return "webm";
    case KICK_VIDEO_GIF: break;
    }
    return "gif";
}

void kick_video_gif_size(const struct kick_video_spec *spec, int *w, int *h)
{
    int gw = spec->gif_width > 0 ? spec->gif_width : spec->width / 2;
    if (gw > spec->width)
        gw = spec->width;
    if (gw < 1)
        gw = 1;
    int gh = (int)lround((double)gw * spec->height / spec->width);
    *w = gw;
    *h = gh < 1 ? 1 : gh;
}

static void av_message(char *err, size_t errlen, const char *what, const char *path, int code)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(code, buf, sizeof buf);
    snprintf(err, errlen, "%s: %s: %s", path, what, buf);
}

/* ---- GIF palette ---------------------------------------------------------- */

struct colour {
    uint8_t c[3];   /* r, g, b */
    uint32_t count; /* pixels of this colour */
    uint32_t key;   /* sort key along a box's axis: that channel, then the colour */
};

static int by_count_desc(const void *a, const void *b)
{
    const struct colour *x = a, *y = b;
    if (x->count != y->count)
        return x->count < y->count ? 1 : -1;
    uint32_t kx = (uint32_t)x->c[0] << 16 | x->c[1] << 8 | x->c[2];
    uint32_t ky = (uint32_t)y->c[0] << 16 | y->c[1] << 8 | y->c[2];
    return kx < ky ? -1 : kx > ky;
}

static int by_key(const void *a, const void *b)
{
    const struct colour *x = a, *y = b;
    return x->key < y->key ? -1 : x->key > y->key;
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

struct box {
    size_t lo, hi; /* colours[lo..hi) */
    int axis;      /* channel with the widest range */
    int range;     /* that range, levels */
};

static void box_measure(const struct colour *c, struct box *b)
{
    int mn[3] = {255, 255, 255}, mx[3] = {0, 0, 0};
    for (size_t i = b->lo; i < b->hi; i++)
        for (int k = 0; k < 3; k++) {
            if (c[i].c[k] < mn[k]) mn[k] = c[i].c[k];
            if (c[i].c[k] > mx[k]) mx[k] = c[i].c[k];
        }
    b->axis = 0;
    for (int k = 1; k < 3; k++)
        if (mx[k] - mn[k] > mx[b->axis] - mn[b->axis])
            b->axis = k;
    b->range = mx[b->axis] - mn[b->axis];
}

/* The palette of the first frame: its most common colours exactly (each
 * covering at least 1/2000 of the picture: the flat areas), then a median
 * cut of the rest (the anti-aliased blends) into the remaining entries.
 * Deterministic: ties are broken by colour value. 0, or -1 out of memory. */
static int gif_make_palette(struct gif_state *g)
{
    size_t n = (size_t)g->w * g->h;
    uint32_t *keys = malloc(n * sizeof *keys);
    if (!keys)
        return -1;
    for (size_t i = 0; i < n; i++)
        keys[i] = (uint32_t)g->rgb[3 * i] << 16 | g->rgb[3 * i + 1] << 8 | g->rgb[3 * i + 2];
    qsort(keys, n, sizeof *keys, cmp_u32);
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (i == 0 || keys[i] != keys[i - 1])
            m++;
    struct colour *c = malloc(m * sizeof *c);
    if (!c) {
        free(keys);
        return -1;
    }
    m = 0;
    for (size_t i = 0; i < n; i++) {
        if (i == 0 || keys[i] != keys[i - 1])
            c[m++] = (struct colour){.c = {(uint8_t)(keys[i] >> 16), (uint8_t)(keys[i] >> 8),
                                           (uint8_t)keys[i]},
                                     .count = 0,
                                     .key = 0};
        c[m - 1].count++;
    }
    free(keys);
    qsort(c, m, sizeof *c, by_count_desc);

    int np = 0;
    size_t exact = 0;
    if (m <= 256) {
        exact = m;
    } else {
        while (exact < GIF_EXACT_MAX && c[exact].count * 2000 >= n)
            exact++;
    }
    for (size_t i = 0; i < exact; i++)
        g->palette[np++] = 0xff000000u | (uint32_t)c[i].c[0] << 16 | c[i].c[1] << 8 | c[i].c[2];

    if (exact < m) {
        struct box boxes[256];
        int nb = 1, target = 256 - np;
        boxes[0] = (struct box){.lo = exact, .hi = m, .axis = 0, .range = 0};
        box_measure(c, &boxes[0]);
        while (nb < target) {
            int best = -1;
            for (int i = 0; i < nb; i++)
                if (boxes[i].hi - boxes[i].lo >= 2 && (best < 0 || boxes[i].range > boxes[best].range))
                    best = i;
            if (best < 0 || boxes[best].range == 0)
                break;
            struct box *b = &boxes[best];
            /* the channel in the top byte, the colour's own value below it:
             * a total order, so the cut does not depend on qsort's whims */
            for (size_t i = b->lo; i < b->hi; i++)
                c[i].key = (uint32_t)c[i].c[b->axis] << 24 | (uint32_t)c[i].c[0] << 16 |
                           (uint32_t)c[i].c[1] << 8 | c[i].c[2];
            qsort(c + b->lo, b->hi - b->lo, sizeof *c, by_key);
            uint64_t total = 0, run = 0;
            for (size_t i = b->lo; i < b->hi; i++)
                total += c[i].count;
            size_t cut = b->lo + 1;
            for (size_t i = b->lo; i < b->hi - 1; i++) {
                run += c[i].count;
                cut = i + 1;
                if (2 * run >= total)
                    break;
            }
            boxes[nb] = (struct box){.lo = cut, .hi = b->hi, .axis = 0, .range = 0};
            b->hi = cut;
            box_measure(c, b);
            box_measure(c, &boxes[nb]);
            nb++;
        }
        for (int i = 0; i < nb; i++) {
            double s[3] = {0, 0, 0}, w = 0;
            for (size_t j = boxes[i].lo; j < boxes[i].hi; j++) {
                for (int k = 0; k < 3; k++)
                    s[k] += (double)c[j].c[k] * c[j].count;
                w += c[j].count;
            }
            uint32_t e = 0xff000000u;
            for (int k = 0; k < 3; k++)
                e |= (uint32_t)lround(s[k] / w) << (16 - 8 * k);
            g->palette[np++] = e;
        }
    }
    free(c);
    for (int i = np; i < 256; i++)
        g->palette[i] = 0xff000000u; /* unused entries: opaque black */
    g->n_palette = np;
    return 0;
}

/* The nearest palette entry to R, G, B (weights 2, 4, 3 for the eye's
 * sensitivity); exact colours of the palette map to themselves. */
static uint8_t gif_nearest(struct gif_state *g, uint8_t r, uint8_t gr, uint8_t b)
{
    uint32_t key = 1u << 24 | (uint32_t)r << 16 | (uint32_t)gr << 8 | b;
    uint32_t slot = (key * 2654435761u) >> (32 - GIF_CACHE_BITS);
    if (g->cache_key[slot] == key)
        return g->cache_idx[slot];
    int best = 0;
    long best_d = -1;
    for (int i = 0; i < g->n_palette; i++) {
        long dr = (long)((g->palette[i] >> 16) & 0xff) - r;
        long dg = (long)((g->palette[i] >> 8) & 0xff) - gr;
        long db = (long)(g->palette[i] & 0xff) - b;
        long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
        if (best_d < 0 || d < best_d) {
            best_d = d;
            best = i;
        }
    }
    g->cache_key[slot] = key;
    g->cache_idx[slot] = (uint8_t)best;
    return (uint8_t)best;
}

/* ---- files ---------------------------------------------------------------- */

static void out_free(struct out *o)
{
    avcodec_free_context(&o->cc);
    av_packet_free(&o->pkt);
    if (o->oc) {
        if (o->oc->pb)
            avio_closep(&o->oc->pb);
        avformat_free_context(o->oc);
        o->oc = NULL;
    }
}

/* Sends FRAME (NULL: flush) to O's encoder and writes what comes out. */
static int out_send(struct out *o, AVFrame *frame, char *err, size_t errlen)
{
    int rc = avcodec_send_frame(o->cc, frame);
    if (rc < 0) {
        av_message(err, errlen, "encoding failed", o->final, rc);
        return -1;
    }
    for (;;) {
        rc = avcodec_receive_packet(o->cc, o->pkt);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
            return 0;
        if (rc < 0) {
            av_message(err, errlen, "encoding failed", o->final, rc);
            return -1;
        }
        av_packet_rescale_ts(o->pkt, o->cc->time_base, o->st->time_base);
        o->pkt->stream_index = o->st->index;
        rc = av_interleaved_write_frame(o->oc, o->pkt);
        if (rc < 0) {
            av_message(err, errlen, "write failed", o->tmp, rc);
            return -1;
        }
    }
}

/* The encoder of one format, its options chosen for slides. */
static int out_open(struct kick_video *v, struct out *o, const char *dir, const char *name,
                    enum kick_video_format fmt, char *err, size_t errlen)
{
    const struct kick_video_spec *s = &v->spec;
    const char *ext = kick_video_ext(fmt);
    o->fmt = fmt;
    snprintf(o->final, sizeof o->final, "%s/%s.%s", dir, name, ext);
    snprintf(o->tmp, sizeof o->tmp, "%s/.%s.%s.tmp-%ld", dir, name, ext, (long)getpid());

    /* Claim the temporary name: a link planted there is not followed. */
    int fd = open(o->tmp, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) {
        snprintf(err, errlen, "%s: %s", o->tmp, strerror(errno));
        return -1;
    }
    close(fd);

    const char *enc_name = fmt == KICK_VIDEO_MP4 ? "libx264" : fmt == KICK_VIDEO_WEBM ? "libvpx-vp9" : "gif";
    const AVCodec *codec = avcodec_find_encoder_by_name(enc_name);
    if (!codec) {
        snprintf(err, errlen, "%s: this FFmpeg has no %s encoder (Debian's libavcodec has it)",
                 o->final, enc_name);
        return -1;
    }
    char url[VIDEO_PATH_MAX + 8];
    snprintf(url, sizeof url, "file:%s", o->tmp);
    int rc = avformat_alloc_output_context2(&o->oc, NULL, fmt == KICK_VIDEO_MP4 ? "mp4" : ext, url);
    if (rc < 0 || !o->oc) {
        av_message(err, errlen, "cannot make the file", o->final, rc < 0 ? rc : AVERROR(ENOMEM));
        return -1;
    }
    o->cc = avcodec_alloc_context3(codec);
    o->pkt = av_packet_alloc();
    o->st = avformat_new_stream(o->oc, NULL);
    if (!o->cc || !o->pkt || !o->st) {
        snprintf(err, errlen, "%s: out of memory", o->final);
        return -1;
    }
    AVCodecContext *cc = o->cc;
    AVRational fps = av_d2q(fmt == KICK_VIDEO_GIF ? s->fps / v->gif->step : s->fps, 1001000);
    cc->time_base = av_inv_q(fps);
    cc->framerate = fps;
    cc->sample_aspect_ratio = (AVRational){1, 1};
    if (fmt == KICK_VIDEO_GIF) {
        cc->width = v->gif->w;
        cc->height = v->gif->h;
        cc->pix_fmt = AV_PIX_FMT_PAL8;
    } else {
        cc->width = s->width;
        cc->height = s->height;
        cc->pix_fmt = AV_PIX_FMT_YUV420P;
        cc->color_range = AVCOL_RANGE_MPEG;
        cc->colorspace = AVCOL_SPC_BT709;
        cc->color_primaries = AVCOL_PRI_BT709;
        cc->color_trc = AVCOL_TRC_BT709;
        cc->gop_size = (int)lround(KEYFRAME_SECONDS * s->fps);
        if (cc->gop_size < 1)
            cc->gop_size = 1;
        cc->thread_count = 0; /* as many as the encoder finds useful */
    }
    if (fmt == KICK_VIDEO_MP4) {
        av_opt_set(cc->priv_data, "preset", X264_PRESET, 0);
        av_opt_set(cc->priv_data, "tune", X264_TUNE, 0);
        av_opt_set(cc->priv_data, "crf", X264_CRF, 0);
    } else if (fmt == KICK_VIDEO_WEBM) {
        cc->bit_rate = 0; /* constant quality */
        av_opt_set_int(cc->priv_data, "crf", VP9_CRF, 0);
        av_opt_set(cc->priv_data, "deadline", "realtime", 0);
        av_opt_set_int(cc->priv_data, "cpu-used", VP9_CPU_USED, 0);
        av_opt_set_int(cc->priv_data, "row-mt", 1, 0);
        av_opt_set_int(cc->priv_data, "lag-in-frames", 0, 0);
        cc->thread_count = 2;
    }
    if (o->oc->oformat->flags & AVFMT_GLOBALHEADER)
        cc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    rc = avcodec_open2(cc, codec, NULL);
    if (rc < 0) {
        av_message(err, errlen, "cannot start the encoder", o->final, rc);
        return -1;
    }
    rc = avcodec_parameters_from_context(o->st->codecpar, cc);
    if (rc < 0) {
        av_message(err, errlen, "cannot start the encoder", o->final, rc);
        return -1;
    }
    o->st->time_base = cc->time_base;
    o->st->avg_frame_rate = fps;
    rc = avio_open(&o->oc->pb, url, AVIO_FLAG_WRITE);
    if (rc < 0) {
        av_message(err, errlen, "cannot write", o->tmp, rc);
        return -1;
    }
    AVDictionary *opts = NULL;
    if (fmt == KICK_VIDEO_MP4)
        av_dict_set(&opts, "movflags", "+faststart", 0); /* moov before mdat */
    rc = avformat_write_header(o->oc, &opts);
    av_dict_free(&opts);
    if (rc < 0) {
        av_message(err, errlen, "cannot write", o->tmp, rc);
        return -1;
    }
    o->header_written = 1;
    return 0;
}

static void video_free(struct kick_video *v, int remove_tmp)
{
    for (int i = 0; i < v->n_out; i++) {
        out_free(&v->out[i]);
        if (remove_tmp)
            unlink(v->out[i].tmp);
    }
    av_frame_free(&v->yuv);
    if (v->gif) {
        sws_freeContext(v->gif->sws);
        free(v->gif->rgb);
        av_frame_free(&v->gif->pal8);
        free(v->gif);
    }
    free(v);
}

struct kick_video *kick_video_open(const char *dir, const char *name, unsigned formats,
                                   const struct kick_video_spec *spec, char *err,
                                   size_t errlen)
{
    if (!formats || spec->width < 2 || spec->height < 2 || !(spec->fps > 0)) {
        snprintf(err, errlen, "%s/%s: no video to make (%dx%d px at %g frames/s)", dir, name,
                 spec->width, spec->height, spec->fps);
        return NULL;
    }
    if ((formats & (KICK_VIDEO_MP4 | KICK_VIDEO_WEBM)) && (spec->width % 2 || spec->height % 2)) {
        snprintf(err, errlen, "%s/%s: mp4 and webm need an even width and height (yuv420p "
                              "halves the colour resolution), not %dx%d px",
                 dir, name, spec->width, spec->height);
        return NULL;
    }
    av_log_set_level(AV_LOG_ERROR); /* no encoder statistics on the terminal */
    struct kick_video *v = calloc(1, sizeof *v);
    if (!v) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    v->spec = *spec;
    if (formats & KICK_VIDEO_GIF) {
        v->gif = calloc(1, sizeof *v->gif);
        if (!v->gif)
            goto oom;
        kick_video_gif_size(spec, &v->gif->w, &v->gif->h);
        double gfps = spec->gif_fps > 0 && spec->gif_fps < spec->fps ? spec->gif_fps : spec->fps;
        v->gif->step = spec->fps / gfps;
        v->gif->rgb = malloc((size_t)3 * v->gif->w * v->gif->h);
        v->gif->pal8 = av_frame_alloc();
        if (!v->gif->rgb || !v->gif->pal8)
            goto oom;
        v->gif->pal8->format = AV_PIX_FMT_PAL8;
        v->gif->pal8->width = v->gif->w;
        v->gif->pal8->height = v->gif->h;
        if (av_frame_get_buffer(v->gif->pal8, 0) < 0)
            goto oom;
    }
    if (formats & (KICK_VIDEO_MP4 | KICK_VIDEO_WEBM)) {
        v->yuv = av_frame_alloc();
        if (!v->yuv)
            goto oom;
        v->yuv->format = AV_PIX_FMT_YUV420P;
        v->yuv->width = spec->width;
        v->yuv->height = spec->height;
        v->yuv->color_range = AVCOL_RANGE_MPEG;
        v->yuv->colorspace = AVCOL_SPC_BT709;
        v->yuv->color_primaries = AVCOL_PRI_BT709;
        v->yuv->color_trc = AVCOL_TRC_BT709;
        if (av_frame_get_buffer(v->yuv, 0) < 0)
            goto oom;
    }
    static const enum kick_video_format order[N_FORMATS] = {KICK_VIDEO_MP4, KICK_VIDEO_WEBM,
                                                            KICK_VIDEO_GIF};
    for (int i = 0; i < N_FORMATS; i++) {
        if (!(formats & order[i]))
            continue;
        struct out *o = &v->out[v->n_out++];
        if (out_open(v, o, dir, name, order[i], err, errlen)) {
            video_free(v, 1);
            return NULL;
        }
    }
    return v;
oom:
    snprintf(err, errlen, "%s/%s: out of memory", dir, name);
    video_free(v, 1);
    return NULL;
}

/* (Re)makes the GIF's scaler for a source of CHANNELS bytes a pixel. */
static int make_gif_scaler(struct kick_video *v, int channels, char *err, size_t errlen)
{
    if (!v->gif || v->gif->sws_channels == channels)
        return 0;
    enum AVPixelFormat src = channels == 4 ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24;
    const struct kick_video_spec *s = &v->spec;
    sws_freeContext(v->gif->sws);
    /* area averaging: a line half a GIF pixel wide becomes a blend, not a gap */
    v->gif->sws = sws_getContext(s->width, s->height, src, v->gif->w, v->gif->h,
                                 AV_PIX_FMT_RGB24, SWS_AREA | SWS_ACCURATE_RND, NULL, NULL, NULL);
    if (!v->gif->sws) {
        snprintf(err, errlen, "cannot convert %dx%d px pictures for video", s->width, s->height);
        return -1;
    }
    v->gif->sws_channels = channels;
    return 0;
}

/* Full-range RGB to BT.709 limited range (Y' 16..235, Cb and Cr 16..240),
 * in 16-bit fixed point: Y' = 16 + 219/255 (0.2126 R + 0.7152 G + 0.0722 B),
 * Cb = 128 + 224/255 (B - Y)/1.8556, Cr = 128 + 224/255 (R - Y)/1.5748, with
 * Y the unscaled luma. */
#define YUV_FIX(c, range) ((int32_t)((c) * (range) / 255.0 * 65536.0 + ((c) < 0 ? -0.5 : 0.5)))
#define YR YUV_FIX(0.2126, 219)
#define YG YUV_FIX(0.7152, 219)
#define YB YUV_FIX(0.0722, 219)
#define UR YUV_FIX(-0.2126 / 1.8556, 224)
#define UG YUV_FIX(-0.7152 / 1.8556, 224)
#define UB YUV_FIX(0.5, 224)
#define VR YUV_FIX(0.5, 224)
#define VG YUV_FIX(-0.7152 / 1.5748, 224)
#define VB YUV_FIX(-0.0722 / 1.5748, 224)

/* RGBA pixels are read as whole words where the bytes R, G, B, A are a
 * word's low to high bytes: the compiler's shifts and masks on 32-bit lanes
 * take half the time of its byte shuffles (a 1080p frame 0.32 against
 * 0.70 ms with AVX-512, 0.83 against 1.38 ms with AVX2; the same bytes).
 * Only the clone for processors without AVX2 is slower, 2.55 against
 * 2.30 ms: SSE2 has no 32-bit multiply. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define RGBA_WORDS 1
#else
#define RGBA_WORDS 0
#endif

static inline __attribute__((always_inline)) uint32_t rgba_word(const uint8_t *p)
{
    uint32_t q;
    memcpy(&q, p, sizeof q);
    return q;
}

/* Y' of a row P of W pixels of CH bytes into Y. */
static inline __attribute__((always_inline)) void luma_row(const uint8_t *restrict p,
                                                           const int ch, int w,
                                                           uint8_t *restrict y)
{
    if (ch == 4 && RGBA_WORDS) {
        for (int x = 0; x < w; x++) {
            const uint32_t q = rgba_word(p + 4 * x);
            y[x] = (uint8_t)((YR * (int32_t)(q & 0xff) + YG * (int32_t)((q >> 8) & 0xff)
                              + YB * (int32_t)((q >> 16) & 0xff) + (16 << 16) + (1 << 15))
                             >> 16);
        }
        return;
    }
    for (int x = 0; x < w; x++)
        y[x] = (uint8_t)((YR * p[ch * x] + YG * p[ch * x + 1] + YB * p[ch * x + 2] + (16 << 16)
                          + (1 << 15)) >> 16);
}

/* Two rows P0, P1 of W (even) pixels of CH bytes: their Y' into Y0, Y1 and
 * the chroma of each 2x2 block, of the block's mean colour, into U, V.
 * Plain loops that the compiler vectorises once CH is a constant. */
static inline __attribute__((always_inline)) void yuv420_rows(
    const uint8_t *restrict p0, const uint8_t *restrict p1, const int ch, int w,
    uint8_t *restrict y0, uint8_t *restrict y1, uint8_t *restrict u, uint8_t *restrict v)
{
    luma_row(p0, ch, w, y0);
    luma_row(p1, ch, w, y1);
    for (int x = 0; x < w / 2; x++) {
        const uint8_t *a = p0 + 2 * ch * x, *b = p1 + 2 * ch * x;
        int32_t r, g, bl;
        if (ch == 4 && RGBA_WORDS) {
            /* R and B of the four pixels summed as two 16-bit halves at once */
            const uint32_t a0 = rgba_word(a), a1 = rgba_word(a + 4);
            const uint32_t b0 = rgba_word(b), b1 = rgba_word(b + 4);
            const uint32_t rb = (a0 & 0x00ff00ff) + (a1 & 0x00ff00ff) + (b0 & 0x00ff00ff)
                                + (b1 & 0x00ff00ff);
            r = (int32_t)(rb & 0xffff);
            bl = (int32_t)(rb >> 16);
            g = (int32_t)(((a0 >> 8) & 0xff) + ((a1 >> 8) & 0xff) + ((b0 >> 8) & 0xff)
                          + ((b1 >> 8) & 0xff));
        } else {
            r = a[0] + a[ch] + b[0] + b[ch];
            g = a[1] + a[ch + 1] + b[1] + b[ch + 1];
            bl = a[2] + a[ch + 2] + b[2] + b[ch + 2];
        }
        /* four pixels summed: two more bits to shift off */
        u[x] = (uint8_t)((UR * r + UG * g + UB * bl + (128 << 18) + (1 << 17)) >> 18);
        v[x] = (uint8_t)((VR * r + VG * g + VB * bl + (128 << 18) + (1 << 17)) >> 18);
    }
}

KICK_CLONES void kick_video_yuv420(const uint8_t *pixels, int channels, size_t stride, int w,
                                   int h, uint8_t *const planes[3], const int linesize[3])
{
    for (int y = 0; y + 1 < h; y += 2) {
        const uint8_t *p0 = pixels + (size_t)y * stride, *p1 = p0 + stride;
        uint8_t *y0 = planes[0] + (size_t)y * linesize[0], *y1 = y0 + linesize[0];
        uint8_t *u = planes[1] + (size_t)(y / 2) * linesize[1];
        uint8_t *v = planes[2] + (size_t)(y / 2) * linesize[2];
        if (channels == 4)
            yuv420_rows(p0, p1, 4, w, y0, y1, u, v);
        else
            yuv420_rows(p0, p1, 3, w, y0, y1, u, v);
    }
}

static struct out *find_out(struct kick_video *v, enum kick_video_format f)
{
    for (int i = 0; i < v->n_out; i++)
        if (v->out[i].fmt == f)
            return &v->out[i];
    return NULL;
}

/* Sends the held frames (yuv, gif->pal8) REPEAT times. */
static int send_held(struct kick_video *v, size_t repeat, char *err, size_t errlen)
{
    for (size_t r = 0; r < repeat; r++) {
        for (int i = 0; i < v->n_out; i++) {
            struct out *o = &v->out[i];
            if (o->fmt == KICK_VIDEO_GIF)
                continue;
            v->yuv->pts = o->next_pts++;
            if (out_send(o, v->yuv, err, errlen))
                return -1;
        }
        struct out *g = find_out(v, KICK_VIDEO_GIF);
        /* GIF frame j shows source frame floor(j * step): emit every j that
         * falls on this source frame (step >= 1, so at most one). */
        while (g && (double)v->gif->next * v->gif->step < (double)v->frames + 1 - 1e-9) {
            v->gif->pal8->pts = v->gif->next++;
            g->next_pts = v->gif->next;
            if (out_send(g, v->gif->pal8, err, errlen))
                return -1;
        }
        v->frames++;
    }
    return 0;
}

int kick_video_add(struct kick_video *v, const uint8_t *pixels, int channels, size_t stride,
                   size_t repeat, char *err, size_t errlen)
{
    if ((channels != 3 && channels != 4) || repeat < 1) {
        snprintf(err, errlen, "bad video frame (%d channels, %zu repeats)", channels, repeat);
        return -1;
    }
    if (make_gif_scaler(v, channels, err, errlen))
        return -1;
    if (v->yuv) {
        int rc = av_frame_make_writable(v->yuv); /* an encoder may still hold the last one */
        if (rc < 0) {
            av_message(err, errlen, "out of memory", "video", rc);
            return -1;
        }
        kick_video_yuv420(pixels, channels, stride, v->spec.width, v->spec.height,
                          v->yuv->data, v->yuv->linesize);
    }
    struct gif_state *g = v->gif;
    if (g) {
        const uint8_t *src[4] = {pixels, NULL, NULL, NULL};
        const int src_stride[4] = {(int)stride, 0, 0, 0};
        uint8_t *dst[4] = {g->rgb, NULL, NULL, NULL};
        int dst_stride[4] = {3 * g->w, 0, 0, 0};
        sws_scale(g->sws, src, src_stride, 0, v->spec.height, dst, dst_stride);
        if (!g->n_palette && gif_make_palette(g)) {
            snprintf(err, errlen, "out of memory for the GIF's palette");
            return -1;
        }
        int rc = av_frame_make_writable(g->pal8);
        if (rc < 0) {
            av_message(err, errlen, "out of memory", "video", rc);
            return -1;
        }
        for (int y = 0; y < g->h; y++) {
            const uint8_t *p = g->rgb + (size_t)3 * g->w * y;
            uint8_t *q = g->pal8->data[0] + (size_t)g->pal8->linesize[0] * y;
            for (int x = 0; x < g->w; x++, p += 3)
                q[x] = gif_nearest(g, p[0], p[1], p[2]);
        }
        memcpy(g->pal8->data[1], g->palette, sizeof g->palette);
    }
    v->have_last = 1;
    return send_held(v, repeat, err, errlen);
}

int kick_video_repeat(struct kick_video *v, size_t repeat, char *err, size_t errlen)
{
    if (!repeat)
        return 0;
    if (!v->have_last) {
        snprintf(err, errlen, "no frame to repeat");
        return -1;
    }
    return send_held(v, repeat, err, errlen);
}

size_t kick_video_frames(const struct kick_video *v) { return v->frames; }

int kick_video_finish(struct kick_video *v, char *err, size_t errlen)
{
    if (!v)
        return 0;
    if (!v->frames) {
        snprintf(err, errlen, "%s: no frames", v->n_out ? v->out[0].final : "video");
        video_free(v, 1);
        return -1;
    }
    for (int i = 0; i < v->n_out; i++) {
        struct out *o = &v->out[i];
        if (out_send(o, NULL, err, errlen)) {
            video_free(v, 1);
            return -1;
        }
        int rc = av_write_trailer(o->oc);
        if (rc >= 0)
            rc = avio_closep(&o->oc->pb);
        if (rc < 0) {
            av_message(err, errlen, "write failed", o->tmp, rc);
            video_free(v, 1);
            return -1;
        }
    }
    for (int i = 0; i < v->n_out; i++) {
        struct out *o = &v->out[i];
        if (rename(o->tmp, o->final)) {
            snprintf(err, errlen, "%s: %s", o->final, strerror(errno));
            video_free(v, 1);
            return -1;
        }
    }
    video_free(v, 0);
    return 0;
}

void kick_video_abort(struct kick_video *v)
{
    if (v)
        video_free(v, 1);
}
