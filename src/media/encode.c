/* encode.c - bounded frame queue, PNG encoder threads and the video thread
 * (see encode.h). */
#include "media/encode.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "kick_config.h"
#if KICK_HAVE_VIDEO
#include "media/video.h"
#endif

/* A PNG to write. */
struct job {
    uint8_t *buf;                /* the pixels (a buffer of the pool) */
    char path[1024];             /* the file */
    int w, h, channels, level;   /* picture size, bytes a pixel, zlib level */
    enum kick_png_filter filter; /* row filter */
};

/* A frame for a video, in submission order. */
struct vjob {
    uint8_t *buf;             /* the pixels, NULL: repeat the video's last frame */
    struct kick_video *video; /* which video */
    int w, channels;          /* row length in pixels, bytes a pixel */
    size_t repeat;            /* frame times to show it (repeats: how many more) */
};

struct kick_encoder {
    pthread_mutex_t mu;                /* guards everything below */
    pthread_cond_t job_ready, buf_free, idle; /* PNG job queued; buffer freed; all done */
    pthread_cond_t vjob_ready, vslot_free;    /* video job queued; room in its queue */
    int nthreads, nbuf;                /* PNG threads; buffers in the pool */
    pthread_t *threads;                /* the PNG threads */
    uint8_t **bufs;                    /* all buffers */
    int *refs;                         /* per buffer: jobs still holding it, 0: free */
    uint8_t **free_bufs;               /* the free ones, nfree of them */
    int nfree;
    struct job *queue;                 /* ring of nbuf PNG jobs */
    int head, count, busy;             /* ring start, jobs queued, jobs being written */
    struct vjob *vqueue;               /* ring of nvq video jobs */
    int nvq, vhead, vcount, vbusy;     /* its size, start, jobs queued, job being encoded */
    pthread_t vthread;                 /* the video thread, once have_vthread */
    int have_vthread;
    int stopping, failed;              /* finish() has begun; a write failed */
    char err[512];                     /* the first failure */
};

/* A frame buffer in 2 MiB pages where the kernel gives them (transparent huge
 * pages, asked for with madvise, which is all a kernel set to `madvise` gives):
 * a 1080p RGBA frame is 8 MB, which in 4 KiB pages costs 2,025 page faults when
 * it is first written and a TLB miss every 4 KiB of each pass over it (the
 * read-back, the PNG filter, yuv420p). Lesson 4: 31,000 page faults instead of
 * 56,000, about 5 % less CPU. */
static uint8_t *frame_alloc(size_t bytes)
{
    const size_t huge = (size_t)2 << 20;
    if (bytes < huge)
        return malloc(bytes);
    const size_t size = (bytes + huge - 1) / huge * huge;
    uint8_t *p = aligned_alloc(huge, size);
    if (p)
        (void)madvise(p, size, MADV_HUGEPAGE); /* a hint: without it, small pages */
    return p;
}

/* Drops one hold on BUF; the last one puts it back in the pool. Locked. */
static void unref_buf(struct kick_encoder *e, uint8_t *buf)
{
    for (int i = 0; i < e->nbuf; i++)
        if (e->bufs[i] == buf) {
            if (--e->refs[i] == 0) {
                e->free_bufs[e->nfree++] = buf;
                pthread_cond_signal(&e->buf_free);
            }
            return;
        }
}

static int all_done(const struct kick_encoder *e)
{
    return !e->count && !e->busy && !e->vcount && !e->vbusy;
}

static void fail(struct kick_encoder *e, const char *msg)
{
    if (!e->failed) {
        e->failed = 1;
        snprintf(e->err, sizeof e->err, "%s", msg);
        pthread_cond_broadcast(&e->buf_free);   /* acquire() returns NULL now */
        pthread_cond_broadcast(&e->vslot_free); /* and push_vjob() gives up */
    }
}

static void *worker(void *arg)
{
    struct kick_encoder *e = arg;
    for (;;) {
        pthread_mutex_lock(&e->mu);
        while (!e->count && !e->stopping)
            pthread_cond_wait(&e->job_ready, &e->mu);
        if (!e->count && e->stopping) {
            pthread_mutex_unlock(&e->mu);
            return NULL;
        }
        struct job j = e->queue[e->head];
        e->head = (e->head + 1) % e->nbuf;
        e->count--;
        e->busy++;
        int skip = e->failed;
        pthread_mutex_unlock(&e->mu);

        char err[512] = "";
        int rc = skip ? 0
                      : kick_png_write(j.path, j.buf, j.w, j.h, j.channels,
                                       (size_t)j.w * j.channels, j.level, j.filter, err, sizeof err);

        pthread_mutex_lock(&e->mu);
        if (rc)
            fail(e, err);
        unref_buf(e, j.buf);
        e->busy--;
        if (all_done(e))
            pthread_cond_broadcast(&e->idle);
        pthread_mutex_unlock(&e->mu);
    }
}

/* The video thread: frames in the order they were submitted. */
static void *video_worker(void *arg)
{
    struct kick_encoder *e = arg;
    for (;;) {
        pthread_mutex_lock(&e->mu);
        while (!e->vcount && !e->stopping)
            pthread_cond_wait(&e->vjob_ready, &e->mu);
        if (!e->vcount && e->stopping) {
            pthread_mutex_unlock(&e->mu);
            return NULL;
        }
        struct vjob j = e->vqueue[e->vhead];
        e->vhead = (e->vhead + 1) % e->nvq;
        e->vcount--;
        e->vbusy++;
        pthread_cond_signal(&e->vslot_free);
        int skip = e->failed;
        pthread_mutex_unlock(&e->mu);

        char err[512] = "";
        int rc = 0;
#if KICK_HAVE_VIDEO
        if (!skip)
            rc = j.buf ? kick_video_add(j.video, j.buf, j.channels, (size_t)j.w * j.channels,
                                        j.repeat, err, sizeof err)
                       : kick_video_repeat(j.video, j.repeat, err, sizeof err);
#else
        (void)skip;
        rc = -1;
        snprintf(err, sizeof err, "this build has no video");
#endif
        pthread_mutex_lock(&e->mu);
        if (rc)
            fail(e, err);
        if (j.buf)
            unref_buf(e, j.buf);
        e->vbusy--;
        if (all_done(e))
            pthread_cond_broadcast(&e->idle);
        pthread_mutex_unlock(&e->mu);
    }
}

struct kick_encoder *kick_encoder_new(int threads, int buffers, size_t frame_bytes, char *err,
                                      size_t errlen)
{
    if (threads <= 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n > 0 ? (int)n : 1;
    }
    if (threads > 16)
        threads = 16;
    if (buffers <= 0)
        buffers = threads + 2;
    struct kick_encoder *e = calloc(1, sizeof *e);
    if (!e)
        goto oom;
    e->nthreads = 0;
    e->nbuf = buffers;
    e->threads = calloc((size_t)threads, sizeof *e->threads);
    e->bufs = calloc((size_t)buffers, sizeof *e->bufs);
    e->free_bufs = calloc((size_t)buffers, sizeof *e->free_bufs);
    e->refs = calloc((size_t)buffers, sizeof *e->refs);
    e->queue = calloc((size_t)buffers, sizeof *e->queue);
    e->nvq = buffers + 4; /* every buffer, and a few repeats besides */
    e->vqueue = calloc((size_t)e->nvq, sizeof *e->vqueue);
    if (!e->threads || !e->bufs || !e->free_bufs || !e->refs || !e->queue || !e->vqueue)
        goto oom;
    for (int i = 0; i < buffers; i++) {
        e->bufs[i] = frame_alloc(frame_bytes);
        if (!e->bufs[i])
            goto oom;
        e->free_bufs[e->nfree++] = e->bufs[i];
    }
    pthread_mutex_init(&e->mu, NULL);
    pthread_cond_init(&e->job_ready, NULL);
    pthread_cond_init(&e->buf_free, NULL);
    pthread_cond_init(&e->idle, NULL);
    pthread_cond_init(&e->vjob_ready, NULL);
    pthread_cond_init(&e->vslot_free, NULL);
    for (int i = 0; i < threads; i++) {
        if (pthread_create(&e->threads[i], NULL, worker, e)) {
            if (i == 0) {
                snprintf(err, errlen, "cannot start an encoder thread");
                kick_encoder_finish(e, NULL, 0);
                return NULL;
            }
            break;
        }
        e->nthreads++;
    }
    return e;
oom:
    snprintf(err, errlen, "out of memory for %d frame buffers", buffers);
    if (e) {
        for (int i = 0; e->bufs && i < buffers; i++)
            free(e->bufs[i]);
        free(e->threads);
        free(e->bufs);
        free(e->free_bufs);
        free(e->refs);
        free(e->queue);
        free(e->vqueue);
        free(e);
    }
    return NULL;
}

uint8_t *kick_encoder_acquire(struct kick_encoder *e)
{
    pthread_mutex_lock(&e->mu);
    while (!e->nfree && !e->failed)
        pthread_cond_wait(&e->buf_free, &e->mu);
    uint8_t *b = NULL;
    if (!e->failed) {
        b = e->free_bufs[--e->nfree];
        for (int i = 0; i < e->nbuf; i++)
            if (e->bufs[i] == b)
                e->refs[i] = 1; /* the caller's, until it submits or releases */
    }
    pthread_mutex_unlock(&e->mu);
    return b;
}

/* Starts the video thread on first use. Locked. 0, -1. */
static int need_video_thread(struct kick_encoder *e)
{
    if (e->have_vthread)
        return 0;
    if (pthread_create(&e->vthread, NULL, video_worker, e)) {
        fail(e, "cannot start the video thread");
        return -1;
    }
    e->have_vthread = 1;
    return 0;
}

/* Queues a video job, waiting for room. Locked. */
static void push_vjob(struct kick_encoder *e, const struct vjob *j)
{
    while (e->vcount == e->nvq && !e->failed)
        pthread_cond_wait(&e->vslot_free, &e->mu);
    if (e->failed) {
        if (j->buf)
            unref_buf(e, j->buf);
        return;
    }
    e->vqueue[(e->vhead + e->vcount) % e->nvq] = *j;
    e->vcount++;
    pthread_cond_signal(&e->vjob_ready);
}

void kick_encoder_submit_job(struct kick_encoder *e, uint8_t *buf,
                             const struct kick_encode_job *job)
{
    pthread_mutex_lock(&e->mu);
    int slot = 0;
    while (slot < e->nbuf && e->bufs[slot] != buf)
        slot++;
    /* the caller's hold becomes the PNG's or the video's; both: one more */
    if (job->png_path && job->video && slot < e->nbuf)
        e->refs[slot]++;
    if (job->png_path) {
        struct job *j = &e->queue[(e->head + e->count) % e->nbuf];
        j->buf = buf;
        snprintf(j->path, sizeof j->path, "%s", job->png_path);
        j->w = job->w;
        j->h = job->h;
        j->channels = job->channels;
        j->level = job->level;
        j->filter = job->filter;
        e->count++;
        pthread_cond_signal(&e->job_ready);
    }
    if (job->video) {
        if (need_video_thread(e) == 0) {
            const struct vjob v = {.buf = buf, .video = job->video, .w = job->w,
                                   .channels = job->channels, .repeat = 1};
            push_vjob(e, &v);
        } else {
            unref_buf(e, buf);
        }
    }
    if (!job->png_path && !job->video)
        unref_buf(e, buf);
    pthread_mutex_unlock(&e->mu);
}

void kick_encoder_repeat(struct kick_encoder *e, struct kick_video *video, size_t repeat)
{
    if (!repeat || !video)
        return;
    pthread_mutex_lock(&e->mu);
    if (need_video_thread(e) == 0) {
        const struct vjob v = {.buf = NULL, .video = video, .w = 0, .channels = 0,
                               .repeat = repeat};
        push_vjob(e, &v);
    }
    pthread_mutex_unlock(&e->mu);
}

void kick_encoder_release(struct kick_encoder *e, uint8_t *buf)
{
    pthread_mutex_lock(&e->mu);
    unref_buf(e, buf);
    pthread_mutex_unlock(&e->mu);
}

int kick_encoder_finish(struct kick_encoder *e, char *err, size_t errlen)
{
    if (!e)
        return 0;
    pthread_mutex_lock(&e->mu);
    while (!all_done(e))
        pthread_cond_wait(&e->idle, &e->mu);
    e->stopping = 1;
    pthread_cond_broadcast(&e->job_ready);
    pthread_cond_broadcast(&e->vjob_ready);
    pthread_mutex_unlock(&e->mu);
    for (int i = 0; i < e->nthreads; i++)
        pthread_join(e->threads[i], NULL);
    if (e->have_vthread)
        pthread_join(e->vthread, NULL);
    int rc = e->failed ? -1 : 0;
    if (rc && err && errlen)
        snprintf(err, errlen, "%s", e->err);
    pthread_mutex_destroy(&e->mu);
    pthread_cond_destroy(&e->job_ready);
    pthread_cond_destroy(&e->buf_free);
    pthread_cond_destroy(&e->idle);
    pthread_cond_destroy(&e->vjob_ready);
    pthread_cond_destroy(&e->vslot_free);
    for (int i = 0; i < e->nbuf; i++)
        free(e->bufs[i]);
    free(e->threads);
    free(e->bufs);
    free(e->free_bufs);
    free(e->refs);
    free(e->queue);
    free(e->vqueue);
    free(e);
    return rc;
}
