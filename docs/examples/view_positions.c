/* Print every VERT_Position of an OB3D file and the vertex indices of every
 * PRIM_Points, read through the zero-copy view (docs/view.md):
 *     view_positions FILE */
#include "ob3d.h"

#include <stdio.h>
#include <stdlib.h>

static uint8_t *read_all(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t cap = 0, got;
    *len = 0;
    if (f == NULL) return NULL;
    do {
        uint8_t *more;
        cap = cap ? cap * 2 : 65536;
        more = (uint8_t *)realloc(buf, cap);
        if (more == NULL) break;
        buf = more;
        got = fread(buf + *len, 1, cap - *len, f);
        *len += got;
    } while (*len == cap);
    fclose(f);
    return buf;
}

int main(int argc, char **argv) {
    size_t len = 0, at = 0;
    uint8_t *buf;
    ob3d_view v;
    ob3d_error err;
    ob3d_chunk_view c;
    if (argc != 2 || (buf = read_all(argv[1], &len)) == NULL) return 2;
    if (ob3d_view_open(buf, len, &v, &err) != 0) {
        char line[1024];
        ob3d_error_format(&err, line, sizeof line);
        fprintf(stderr, "%s\n", line);
        free(buf);
        return 1;
    }
    while (ob3d_view_chunk(&v, &at, &c)) {
        ob3d_record_cursor rc = ob3d_record_cursor_start();
        ob3d_tag_view t;
        if (c.kind == OB3D_CHUNK_VERT) {
            ob3d_vert_record_view rec;
            while (ob3d_view_vert_record(&v, &c, &rc, &rec)) {
                while (ob3d_view_tag(&v, &rec.tags, &t)) {
                    if (t.id == OB3D_TAG_VERT_POSITION) {
                        const ob3d_float *p = t.u.vert_position.position;
                        printf("position %.17g %.17g %.17g\n", ob3d_float_value(&p[0]),
                               ob3d_float_value(&p[1]), ob3d_float_value(&p[2]));
                    }
                }
            }
        } else if (c.kind == OB3D_CHUNK_PRIM) {
            ob3d_prim_record_view rec;
            while (ob3d_view_prim_record(&v, &c, &rc, &rec)) {
                while (ob3d_view_tag(&v, &rec.tags, &t)) {
                    if (t.id == OB3D_TAG_PRIM_POINTS) {
                        const ob3d_array_view *pts = &t.u.prim_points.points;
                        uint32_t k;
                        printf("points");
                        for (k = 0; k < pts->count; k++) printf(" %lu", (unsigned long)ob3d_array_u32(pts, k));
                        printf("\n");
                    }
                }
            }
        }
    }
    free(buf);
    return 0;
}
