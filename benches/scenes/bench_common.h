/*
 * bench_common.h - shared harness for the swgl-vs-Mesa benchmark scenes.
 *
 * A scene file defines:
 *     #define SCENE_NAME "name"
 *     #define SCENE_DEFAULT_FRAMES n
 *     static void scene_init(int width, int height);   once, outside timing
 *     static void scene_frame(int frame);              draws one frame
 * and then includes this header, which provides main():
 *
 *     scene [frames] [WIDTHxHEIGHT | WIDTH HEIGHT] [--warmup N] [--ppm FILE]
 *
 * A scene may also define SCENE_STENCIL_BITS (default 0) and SCENE_WIDTH,
 * SCENE_HEIGHT (default 1024x768) before the include.
 *
 * main() creates an OSMesa RGBA context with a 24-bit depth buffer, runs
 * the warm-up frames, then times `frames` frames with CLOCK_MONOTONIC,
 * calling glFinish() at the end of every frame. It prints exactly one line
 * on stdout:  ms_per_frame=<float>
 * and diagnostics on stderr: renderer/vendor strings, thread count of the
 * process (to check LP_NUM_THREADS took effect), a checksum of the colour
 * buffer of frame 0 (redrawn after the timed frames), its mean colour and the fraction of pixels that differ
 * from the clear colour (these last two should agree closely between
 * implementations even when rasterization rules make the checksum differ).
 * The environment variable BENCH_PPM=FILE is the same as --ppm FILE.
 */
#ifndef BENCH_COMMON_H
#define BENCH_COMMON_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static void scene_init(int width, int height);
static void scene_frame(int frame);

#ifndef SCENE_STENCIL_BITS
#define SCENE_STENCIL_BITS 0
#endif
/* The default size (a scene may define its own). */
#ifndef SCENE_WIDTH
#define SCENE_WIDTH 1024
#endif
#ifndef SCENE_HEIGHT
#define SCENE_HEIGHT 768
#endif

/* Deterministic generator so every implementation draws the same data. */
static uint32_t bench_rng_state = 0x12345678u;

static uint32_t bench_rand_u32(void)
{
    uint32_t x = bench_rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    bench_rng_state = x;
    return x;
}

/* Uniform float in [lo, hi). */
static float bench_randf(float lo, float hi)
{
    return lo + (hi - lo) * (float)(bench_rand_u32() >> 8) * (1.0f / 16777216.0f);
}

static double bench_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static int bench_count_threads(void)
{
    DIR *d = opendir("/proc/self/task");
    int n = 0;
    struct dirent *e;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        if (e->d_name[0] != '.')
            n++;
    closedir(d);
    return n;
}

static void bench_usage(const char *argv0)
{
    fprintf(stderr,
            "usage: %s [frames] [WIDTHxHEIGHT | WIDTH HEIGHT] [--warmup N] [--ppm FILE]\n",
            argv0);
}

static int bench_write_ppm(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y, x;
    if (!f)
        return -1;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    /* OSMesa's buffer is bottom-up by default; PPM is top-down. */
    for (y = h - 1; y >= 0; y--) {
        const unsigned char *row = rgba + (size_t)y * (size_t)w * 4;
        for (x = 0; x < w; x++)
            fwrite(row + (size_t)x * 4, 1, 3, f);
    }
    return fclose(f);
}

int main(int argc, char **argv)
{
    int frames = SCENE_DEFAULT_FRAMES;
    int width = SCENE_WIDTH, height = SCENE_HEIGHT;
    int warmup = -1;
    const char *ppm = getenv("BENCH_PPM");
    int positional = 0;
    int i;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--warmup") == 0 && i + 1 < argc) {
            warmup = atoi(argv[++i]);
        } else if (strcmp(a, "--ppm") == 0 && i + 1 < argc) {
            ppm = argv[++i];
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            bench_usage(argv[0]);
            return 0;
        } else if (a[0] >= '0' && a[0] <= '9') {
            if (strchr(a, 'x')) {
                if (sscanf(a, "%dx%d", &width, &height) != 2) {
                    bench_usage(argv[0]);
                    return 2;
                }
            } else if (positional == 0) {
                frames = atoi(a);
            } else if (positional == 1) {
                width = atoi(a);
            } else if (positional == 2) {
                height = atoi(a);
            }
            positional++;
        } else {
            bench_usage(argv[0]);
            return 2;
        }
    }
    if (frames < 1 || width < 1 || height < 1 || width > 16384 || height > 16384) {
        bench_usage(argv[0]);
        return 2;
    }
    if (warmup < 0)
        warmup = frames >= 10 ? 2 : 1;

#ifndef SCENE_ACCUM_BITS
#define SCENE_ACCUM_BITS 0 /* a scene that needs an accumulation buffer defines 16 */
#endif
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, SCENE_STENCIL_BITS, SCENE_ACCUM_BITS, NULL);
    if (!ctx) {
        fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", SCENE_NAME);
        return 1;
    }
    size_t bytes = (size_t)width * (size_t)height * 4;
    unsigned char *buf = malloc(bytes);
    if (!buf) {
        fprintf(stderr, "%s: out of memory\n", SCENE_NAME);
        return 1;
    }
    memset(buf, 0, bytes);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "%s: OSMesaMakeCurrent failed\n", SCENE_NAME);
        return 1;
    }

    const char *renderer = (const char *)glGetString(GL_RENDERER);
    const char *vendor = (const char *)glGetString(GL_VENDOR);
    fprintf(stderr, "scene=%s size=%dx%d frames=%d warmup=%d\n", SCENE_NAME, width,
            height, frames, warmup);
    fprintf(stderr, "renderer=%s\n", renderer ? renderer : "(null)");
    fprintf(stderr, "vendor=%s\n", vendor ? vendor : "(null)");

    glViewport(0, 0, width, height);
    scene_init(width, height);
    glFinish();

    for (i = 0; i < warmup; i++) {
        scene_frame(i);
        glFinish();
    }

    double t0 = bench_now_ms();
    for (i = 0; i < frames; i++) {
        scene_frame(warmup + i);
        glFinish();
    }
    double t1 = bench_now_ms();

    /* Untimed: redraw frame 0 so the summary below describes the same
     * picture whatever the frame count (smalltris rotates per frame). */
    scene_frame(0);
    glFinish();

    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        fprintf(stderr, "gl_error=0x%04x\n", (unsigned)err);

    /* Summary of frame 0: FNV-1a 64 of the RGBA bytes, mean colour,
     * and coverage = fraction of pixels whose RGB is not black (every scene
     * clears to black). */
    uint64_t h = 0xcbf29ce484222325ull;
    double sum[3] = {0, 0, 0};
    size_t covered = 0, p, npix = (size_t)width * (size_t)height;
    for (p = 0; p < bytes; p++) {
        h ^= buf[p];
        h *= 0x100000001b3ull;
    }
    for (p = 0; p < npix; p++) {
        const unsigned char *px = buf + p * 4;
        sum[0] += px[0];
        sum[1] += px[1];
        sum[2] += px[2];
        if (px[0] | px[1] | px[2])
            covered++;
    }
    fprintf(stderr, "threads=%d\n", bench_count_threads());
    fprintf(stderr, "checksum=%016llx mean=%.2f,%.2f,%.2f coverage=%.4f\n",
            (unsigned long long)h, sum[0] / npix, sum[1] / npix, sum[2] / npix,
            (double)covered / (double)npix);
    if (ppm && ppm[0]) {
        if (bench_write_ppm(ppm, buf, width, height) != 0)
            fprintf(stderr, "%s: could not write %s\n", SCENE_NAME, ppm);
        else
            fprintf(stderr, "ppm=%s\n", ppm);
    }

    printf("ms_per_frame=%.4f\n", (t1 - t0) / frames);
    fflush(stdout);

    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

#endif /* BENCH_COMMON_H */
