/*
 * fuzz/fuzz_movingai.c - the MovingAI reader: a .map file and a .scen file.
 *
 * Input: the map's bytes, then optionally a NUL byte, one byte of scenario
 * index and the .scen bytes. When the map loads, the scenario is read
 * against its height and the points it gives must be finite.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fuzz.h"
#include "mapcheck.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char map_path[128], scen_path[128];
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    const uint8_t *sep = memchr(data, 0, size);
    size_t map_len = sep != NULL ? (size_t)(sep - data) : size;
    imoabc_status_t s;

    if (fuzz_write_file("in.map", data, map_len, map_path, sizeof map_path) != 0) return 0;
    s = fuzz_map_check(map_path, &info);
    remove(map_path);
    if (sep != NULL && map_len + 1 < size) {
        int32_t index = (int32_t)data[map_len + 1] - 8; /* a few negative indices too */
        int32_t width = s == IMOABC_OK ? info.width : 4;
        int32_t height = s == IMOABC_OK ? info.height : 4;
        double res = s == IMOABC_OK ? info.resolution : 1.0;
        imoabc_point_t a, b;
        const uint8_t *scen = data + map_len + 2;
        size_t scen_len = size - map_len - 2;
        if (fuzz_write_file("in.scen", scen, scen_len, scen_path, sizeof scen_path) != 0)
            return 0;
        s = imoabc_scen_read(scen_path, index, width, height, res, &a, &b, &err);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_IO || s == IMOABC_ERR_PARSE ||
                   s == IMOABC_ERR_INVAL);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(isfinite(a.x) && isfinite(a.y) && isfinite(b.x) && isfinite(b.y));
        }
        remove(scen_path);
    }
    return 0;
}
