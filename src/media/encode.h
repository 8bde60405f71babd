/* encode.h - PNG encoder threads and a video thread fed from a bounded queue.
 *
 * The renderer takes a free frame buffer (blocking while all are in
 * flight), fills it and submits it with its file name; an encoder thread
 * writes the PNG and gives the buffer back. A fixed number of buffers: the
 * memory in use does not grow with the length of the run. Each file depends
 * only on its own pixels, so the output does not depend on thread order.
 *
 * A buffer can also be the next frame of a video (media/video.h): one video
 * thread takes those in the order they were submitted, so a frame goes to
 * the PNG encoder and the video encoder from the same memory, and the
 * buffer is free again once both are done with it.
 */
#ifndef KICK_MEDIA_ENCODE_H
#define KICK_MEDIA_ENCODE_H

#include <stddef.h>
#include <stdint.h>

#include "media/png.h"

struct kick_encoder;
struct kick_video;

/* What to do with one submitted buffer. */
struct kick_encode_job {
    const char *png_path;        /* PNG file to write, NULL: none */
    int w, h, channels;          /* the picture in the buffer (channels 3 or 4) */
    int level;                   /* zlib level of the PNG */
    enum kick_png_filter filter; /* row filter of the PNG */
    struct kick_video *video;    /* append as its next frame, NULL: none */
};

/* THREADS encoders (0: one per online CPU), BUFFERS frames of FRAME_BYTES
 * each (0: threads + 2). NULL with a message on failure. */
struct kick_encoder *kick_encoder_new(int threads, int buffers, size_t frame_bytes, char *err,
                                      size_t errlen);
/* A free buffer (waits for one). NULL once an encoder has failed. */
uint8_t *kick_encoder_acquire(struct kick_encoder *e);
/* Queues BUF (from acquire) for what JOB says; BUF is free again when the
 * PNG is written and the video has taken the frame. */
void kick_encoder_submit_job(struct kick_encoder *e, uint8_t *buf,
                             const struct kick_encode_job *job);
/* Queues REPEAT more frame times of the last frame VIDEO got (after the
 * frames submitted so far). */
void kick_encoder_repeat(struct kick_encoder *e, struct kick_video *video, size_t repeat);
/* Gives back a buffer that will not be submitted. */
void kick_encoder_release(struct kick_encoder *e, uint8_t *buf);
/* Waits for every queued frame, stops the threads, frees everything.
 * 0, or -1 with the first failure's message. */
int kick_encoder_finish(struct kick_encoder *e, char *err, size_t errlen);

#endif
