/* video.h - videos of a frame sequence through FFmpeg's libraries.
 *
 * One writer takes the frames of one picture (the slide) in order and
 * writes any of three files beside each other:
 *   NAME.mp4   H.264 (libx264) in yuv420p, BT.709 limited range, with the
 *              index (moov) before the data (+faststart), so it plays while
 *              it downloads and in PowerPoint, Keynote and every browser;
 *   NAME.webm  VP9 (libvpx) in yuv420p;
 *   NAME.gif   scaled (half size, 15 frames/s unless told otherwise), one
 *              palette made from the first frame for the whole file.
 * Frames go straight from memory into libavcodec: no PNG round trip.
 *
 * Each file is written under a temporary name in the same folder
 * (".NAME.EXT.tmp-PID") and renamed onto NAME.EXT only when it is complete,
 * so a failed or interrupted run leaves the previous file as it was.
 *
 * Why one GIF palette for the whole file and not one per frame: the GIF
 * encoder only stores the part of a frame that differs from the one before,
 * which is what keeps a GIF of a slide small, and it compares palette
 * indices; with a palette per frame that comparison would be wrong. The
 * first frame of a slide already holds every colour of its theme (the
 * legend shows each curve's colour); colours that appear later (a blend at
 * a new angle) take the nearest entry. Flat colours of the first frame are
 * kept exactly, so the background, ink and legs are not shifted.
 *
 * Not thread-safe: one thread feeds one writer (media/encode.c's video
 * thread). Part of the media library when the build has video
 * (KICK_HAVE_VIDEO), linked only into the renderer; the core builds
 * without it.
 */
#ifndef KICK_MEDIA_VIDEO_H
#define KICK_MEDIA_VIDEO_H

#include <stddef.h>
#include <stdint.h>

/* The files a writer makes, as bits. */
enum kick_video_format {
    KICK_VIDEO_MP4 = 1u << 0,  /* NAME.mp4: H.264 */
    KICK_VIDEO_WEBM = 1u << 1, /* NAME.webm: VP9 */
    KICK_VIDEO_GIF = 1u << 2   /* NAME.gif: palette, scaled */
};

struct kick_video_spec {
    int width, height; /* px of the frames handed in (even for mp4 and webm) */
    double fps;        /* frames per second of playback, > 0 */
    int gif_width;     /* px of the GIF, 1..width (0: half the width) */
    double gif_fps;    /* frames per second of the GIF, > 0 (capped at fps) */
};

struct kick_video;

/* Starts the files FORMATS asks for, DIR/NAME.mp4 and so on (DIR exists).
 * NULL with a message on failure (nothing is left behind). */
struct kick_video *kick_video_open(const char *dir, const char *name, unsigned formats,
                                   const struct kick_video_spec *spec, char *err,
                                   size_t errlen);

/* Appends a frame of width x height pixels of CHANNELS bytes (4: RGBA, the
 * alpha byte ignored; 3: RGB), rows top first, STRIDE bytes apart, shown
 * for REPEAT (>= 1) frame times. 0, or -1 with a message. */
int kick_video_add(struct kick_video *v, const uint8_t *pixels, int channels, size_t stride,
                   size_t repeat, char *err, size_t errlen);

/* Shows the last frame added for REPEAT more frame times (the hold at the
 * end of a run). 0, or -1 with a message. */
int kick_video_repeat(struct kick_video *v, size_t repeat, char *err, size_t errlen);

/* Frames added so far (repeats included). */
size_t kick_video_frames(const struct kick_video *v);

/* Finishes every file and renames it into place; frees V. 0, or -1 with a
 * message (then no file was replaced). */
int kick_video_finish(struct kick_video *v, char *err, size_t errlen);

/* Throws the temporary files away (the old files stay); frees V. */
void kick_video_abort(struct kick_video *v);

/* The frame for MP4 and WebM: W x H (even) pixels of CHANNELS bytes (4:
 * RGBA, 3: RGB), rows STRIDE apart, as BT.709 limited-range yuv420p into
 * PLANES (Y', Cb, Cr; rows LINESIZE apart): Y' of each pixel, the chroma of
 * each 2x2 block's mean colour, all rounded to nearest. By hand, not by
 * libswscale: at the accuracy the slides need (full-chroma input, accurate
 * rounding) sws_scale takes 2.8 ms for a 1080p RGBA frame here, this 1.4
 * ms with AVX2 and 0.8 ms with AVX-512 (bench_video, part C). */
void kick_video_yuv420(const uint8_t *pixels, int channels, size_t stride, int w, int h,
                       uint8_t *const planes[3], const int linesize[3]);

/* The extension of one format ("mp4", "webm", "gif"). */
const char *kick_video_ext(enum kick_video_format f);

/* The GIF's size for a spec: gif_width (0: half the width) and the height
 * that keeps the aspect ratio, both at least 1. */
void kick_video_gif_size(const struct kick_video_spec *spec, int *w, int *h);

#endif
