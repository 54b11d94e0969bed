/*
 * fuzz/fuzz_csv.c - the CSV readers of imoabc-render (front, paths and
 * hypervolume files). Input: one selector byte, then the file's bytes.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fuzz.h"
#include "imoabc/render.h"

#define CAP 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static imoabc_path_t paths[CAP];
    imoabc_objectives_t objs[CAP];
    double hv[CAP * 8];
    char path[128], msg[IMOABC_ERROR_TEXT_MAX];
    imoabc_error_t err;
    int32_t count = -1, knee = -2, runs = -1, iters = -1, i;
    imoabc_status_t s;
    int which;

    if (size < 1) return 0;
    which = data[0] % 3;
    if (fuzz_write_file("in.csv", data + 1, size - 1, path, sizeof path) != 0) return 0;
    memset(&err, 0, sizeof err);
    if (which == 0) {
        s = imoabc_render_read_front_csv(path, objs, CAP, &count, &knee, &err);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(count >= 0 && count <= CAP);
            FUZZ_CHECK(knee >= -1 && knee < count);
            for (i = 0; i < count; i++)
                FUZZ_CHECK(isfinite(objs[i].length) && isfinite(objs[i].safety));
        }
    } else if (which == 1) {
        s = imoabc_render_read_paths_csv(path, paths, CAP, &count, &err);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(count >= 0 && count <= CAP);
            for (i = 0; i < count; i++)
                FUZZ_CHECK(paths[i].count >= 2 && paths[i].count <= IMOABC_MAX_PATH_POINTS);
        }
    } else {
        s = imoabc_render_read_hv_csv(path, hv, CAP * 8, &runs, &iters, &err);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(runs >= 0 && iters >= 0 && (long)runs * iters <= CAP * 8);
            for (i = 0; i < runs * iters; i++) FUZZ_CHECK(hv[i] >= 0.0 && hv[i] <= 1.0);
        }
    }
    FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_IO || s == IMOABC_ERR_PARSE ||
               s == IMOABC_ERR_CAPACITY || s == IMOABC_ERR_INVAL);
    FUZZ_CHECK(memchr(err.file, '\0', sizeof err.file) != NULL);
    FUZZ_CHECK(memchr(err.reason, '\0', sizeof err.reason) != NULL);
    FUZZ_CHECK(strlen(imoabc_error_format(&err, msg, sizeof msg)) < sizeof msg);
    remove(path);
    return 0;
}
