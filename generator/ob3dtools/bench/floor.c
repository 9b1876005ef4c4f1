/* The floor: a minimal hand-written decoder of the mesh workload only.
 * It walks the chunks, checks every bound, and byte-swaps the vertices'
 * coordinates and the triangles' point indices into flat arrays: the least
 * work any OB3D decoder can do on this file.  Not a general decoder.
 *
 *   floor FILE REPEAT   prints {"times": [...], "peak_rss_mib": N} once every run
 *   has succeeded; a file it cannot read gives one line on stderr, exit 1 or 2. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint32_t be32(const uint8_t *p) {
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}

typedef struct { float *xyz; size_t nv; uint32_t *idx; size_t ni; } mesh_t;

static int decode(const uint8_t *d, size_t len, mesh_t *m) {
    size_t pos = 12, end;
    if (len < 12 || memcmp(d, "FORM", 4) || memcmp(d + 8, "OB3D", 4)) return -1;
    end = 8 + (size_t)be32(d + 4);
    if (end != len) return -1; /* the FORM is the whole file: nothing cut, nothing after it */
    while (pos + 8 <= end) {
        size_t size = be32(d + pos + 4), body = pos + 8, p = body + 4, i, n;
        if (size > end - body) return -1;
        if (!memcmp(d + pos, "VERT", 4) || !memcmp(d + pos, "PRIM", 4)) {
            int vert = d[pos] == 'V';
            if (size < 4) return -1;
            n = be32(d + body);
            if (n > size / 16) return -1;
            if (vert) { m->xyz = (float *)malloc(n * 3 * sizeof(float)); m->nv = n; }
            else { m->idx = (uint32_t *)malloc(n * 3 * sizeof(uint32_t)); m->ni = n; }
            for (i = 0; i < n; i++) {
                uint32_t numtags, k;
                if (p + 8 > body + size) return -1;
                numtags = be32(d + p);
                if (numtags != 1) return -1;
                if (vert) {
                    if (p + 20 > body + size || be32(d + p + 4) != 0x00010000u) return -1;
                    for (k = 0; k < 3; k++) { uint32_t b = be32(d + p + 8 + 4 * k); memcpy(&m->xyz[3 * i + k], &b, 4); }
                    p += 20;
                } else {
                    if (p + 24 > body + size || be32(d + p + 4) != 0x00030000u || be32(d + p + 8) != 3) return -1;
                    for (k = 0; k < 3; k++) m->idx[3 * i + k] = be32(d + p + 12 + 4 * k);
                    p += 24;
                }
            }
        }
        pos = body + size + (size & 1);
    }
    return pos == end ? 0 : -1; /* the chunks fill the FORM, each odd one padded */
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static double peak_rss_mib(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    double kib = 0;
    if (!f) return 0;
    while (fgets(line, sizeof line, f)) if (!strncmp(line, "VmHWM:", 6)) kib = atof(line + 6);
    fclose(f);
    return kib / 1024.0;
}

int main(int argc, char **argv) {
    FILE *f;
    long len;
    uint8_t *data;
    double *times;
    int repeat, r;
    if (argc != 3 || (repeat = atoi(argv[2])) < 1 || repeat > 1000000) {
        fprintf(stderr, "usage: floor FILE N   (time N decodes of a mesh workload after a warm-up; JSON on stdout)\n");
        return 2;
    }
    f = fopen(argv[1], "rb");
    if (!f) { fprintf(stderr, "cannot read %s\n", argv[1]); return 2; }
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    data = (uint8_t *)malloc(len > 0 ? (size_t)len : 1u);
    times = (double *)malloc(sizeof(double) * (size_t)repeat);
    if (!data || !times || len < 0 || fread(data, 1, (size_t)len, f) != (size_t)len) {
        fprintf(stderr, "cannot read %s\n", argv[1]);
        return 2;
    }
    fclose(f);
    for (r = 0; r <= repeat; r++) {
        mesh_t m = {0, 0, 0, 0};
        double t0 = now(), t1;
        if (decode(data, (size_t)len, &m) != 0) {
            /* the floor reads only the bench's mesh workload: a file of other chunks, or a broken one, is refused */
            fprintf(stderr, "not a valid mesh workload (VERT records of one position tag, PRIM records of one three-point tag)\n");
            return 1;
        }
        t1 = now();
        if (r > 0) times[r - 1] = t1 - t0; /* run 0 is the warm-up */
        free(m.xyz);
        free(m.idx);
    }
    printf("{\"times\": [");
    for (r = 0; r < repeat; r++) printf("%s%.9f", r ? ", " : "", times[r]);
    printf("], \"peak_rss_mib\": %.2f}\n", peak_rss_mib());
    free(times);
    free(data);
    return 0;
}
