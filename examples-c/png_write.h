/*
 * png_write.h: a tiny PNG writer shared by the example programs.
 *
 * A PNG file is an 8-byte signature followed by chunks; each chunk is
 *   length (4 bytes, big endian) | type (4 ASCII letters) | data | CRC-32 of type+data.
 * We write three chunks:
 *   IHDR  width, height, 8 bits per channel, colour type 2 (RGB);
 *   IDAT  the image as a zlib stream;
 *   IEND  the end marker.
 * The image data is one filter byte (0 = "none") before every row of RGB
 * bytes. A zlib stream is a 2-byte header, deflate data and the Adler-32 of
 * the uncompressed bytes. Deflate allows "stored" blocks (no compression,
 * at most 65535 bytes each), which keeps this writer a few dozen lines:
 * the files are larger than necessary but every PNG viewer reads them.
 *
 * Usage:
 *   png_write_rgba("out.png", w, h, pixels, 1);
 * where pixels holds w*h RGBA bytes (as returned by glReadPixels with
 * GL_RGBA/GL_UNSIGNED_BYTE). The alpha channel is dropped. With
 * bottom_up != 0 the first row in memory is the bottom row of the image,
 * which is OpenGL's convention; PNG rows go from top to bottom.
 */
#ifndef EXAMPLES_PNG_WRITE_H
#define EXAMPLES_PNG_WRITE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* CRC-32 (polynomial 0xEDB88320, reflected), as PNG requires. */
static unsigned long png_crc_update(unsigned long crc, const unsigned char *p, size_t n)
{
    static unsigned long table[256];
    static int have_table = 0;
    if (!have_table) {
        for (unsigned long i = 0; i < 256; i++) {
            unsigned long c = i;
            for (int k = 0; k < 8; k++)
                c = (c & 1) ? 0xEDB88320UL ^ (c >> 1) : c >> 1;
            table[i] = c;
        }
        have_table = 1;
    }
    crc ^= 0xFFFFFFFFUL;
    for (size_t i = 0; i < n; i++)
        crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
    return crc ^ 0xFFFFFFFFUL;
}

static void png_put32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

/* Write one chunk: length, type, data, CRC over type and data. */
static int png_chunk(FILE *f, const char *type, const unsigned char *data, size_t n)
{
    unsigned char b[4];
    unsigned long crc;
    png_put32(b, (unsigned long)n);
    if (fwrite(b, 1, 4, f) != 4 || fwrite(type, 1, 4, f) != 4)
        return -1;
    if (n && fwrite(data, 1, n, f) != n)
        return -1;
    crc = png_crc_update(0, (const unsigned char *)type, 4);
    crc = png_crc_update(crc, data, n);
    png_put32(b, crc);
    return fwrite(b, 1, 4, f) == 4 ? 0 : -1;
}

/* Returns 0 on success, -1 on failure (message on stderr). */
static int png_write_rgba(const char *path, int w, int h, const unsigned char *rgba, int bottom_up)
{
    static const unsigned char signature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
    size_t row = 1 + 3 * (size_t)w;          /* filter byte + RGB */
    size_t raw_len = row * (size_t)h;
    size_t nblocks = raw_len / 65535 + 1;    /* stored blocks of <= 65535 bytes */
    size_t z_len = 2 + nblocks * 5 + raw_len + 4;
    unsigned char *raw = malloc(raw_len), *z = malloc(z_len), ihdr[13];
    unsigned long s1 = 1, s2 = 0;             /* Adler-32 halves */
    size_t zi = 0, done = 0;
    int status = -1;
    FILE *f = NULL;

    if (!raw || !z)
        goto out;

    /* 1. Filtered scanlines: filter 0, then RGB, top row first. */
    for (int y = 0; y < h; y++) {
        int src_y = bottom_up ? h - 1 - y : y;
        const unsigned char *s = rgba + (size_t)src_y * w * 4;
        unsigned char *d = raw + (size_t)y * row;
        *d++ = 0;
        for (int x = 0; x < w; x++, s += 4) {
            *d++ = s[0];
            *d++ = s[1];
            *d++ = s[2];
        }
    }

    /* 2. zlib stream: header (deflate, 32K window, no dictionary, the
     *    check bits make 0x7801 a multiple of 31), stored blocks, Adler-32. */
    z[zi++] = 0x78;
    z[zi++] = 0x01;
    do {
        size_t n = raw_len - done > 65535 ? 65535 : raw_len - done;
        int last = done + n == raw_len;
        z[zi++] = (unsigned char)last;        /* BFINAL bit, BTYPE = 00 (stored) */
        z[zi++] = (unsigned char)(n & 0xFF);  /* LEN, little endian */
        z[zi++] = (unsigned char)(n >> 8);
        z[zi++] = (unsigned char)(~n & 0xFF); /* NLEN = ones' complement of LEN */
        z[zi++] = (unsigned char)((~n >> 8) & 0xFF);
        memcpy(z + zi, raw + done, n);
        zi += n;
        done += n;
    } while (done < raw_len);
    for (size_t i = 0; i < raw_len; i++) {
        s1 = (s1 + raw[i]) % 65521;
        s2 = (s2 + s1) % 65521;
    }
    png_put32(z + zi, (s2 << 16) | s1);
    zi += 4;

    /* 3. The file. */
    png_put32(ihdr, (unsigned long)w);
    png_put32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;   /* bits per channel */
    ihdr[9] = 2;   /* colour type: RGB */
    ihdr[10] = 0;  /* compression: deflate */
    ihdr[11] = 0;  /* filter method 0 */
    ihdr[12] = 0;  /* no interlace */
    f = fopen(path, "wb");
    if (!f)
        goto out;
    if (fwrite(signature, 1, 8, f) == 8 &&
        png_chunk(f, "IHDR", ihdr, 13) == 0 &&
        png_chunk(f, "IDAT", z, zi) == 0 &&
        png_chunk(f, "IEND", NULL, 0) == 0)
        status = 0;
    if (fclose(f) != 0)
        status = -1;
out:
    if (status != 0)
        fprintf(stderr, "png_write_rgba: cannot write %s\n", path);
    free(raw);
    free(z);
    return status;
}

#endif
