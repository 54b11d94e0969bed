/*
 * fuzz/fuzz_lcm_log.c - the LCM log reader of imoabc-render
 * (src/lcm/logread.h). Input: the log file's bytes.
 *
 * Contract: it ends (each call moves on through the file), every event it
 * frames lies inside the file after the one before, the framed events and
 * the skipped bytes add up to the file, a damaged stretch is counted when
 * bytes were skipped, and a payload read is the length its frame says.
 */
#include <stdio.h>
#include <string.h>

#include "fuzz.h"
#include "lcm/logread.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imoabc_log_reader_t r;
    imoabc_log_event_t ev;
    const uint8_t *payload;
    char path[128];
    imoabc_error_t err;
    int64_t end = 0, framed = 0, rounds = 0;
    imoabc_status_t st;
    int got;

    if (fuzz_write_file("in.lcmlog", data, size, path, sizeof path) != 0) return 0;
    st = imoabc_log_open(&r, path, 4096, &err);
    FUZZ_CHECK(st == IMOABC_OK);
    FUZZ_CHECK(r.size == (int64_t)size);
    while ((got = imoabc_log_next(&r, &ev, &err)) == 1) {
        int64_t len = IMOABC_LOG_HEADER + (int64_t)strlen(ev.channel) + ev.datalen;
        FUZZ_CHECK(++rounds <= (int64_t)size);
        FUZZ_CHECK(ev.offset >= end);
        FUZZ_CHECK(ev.channel[0] != '\0' && ev.datalen >= 0);
        FUZZ_CHECK(ev.offset + len <= (int64_t)size);
        FUZZ_CHECK(memcmp(data + ev.offset, "\xED\xA1\xDA\x01", 4) == 0);
        end = ev.offset + len;
        framed += len;
        st = imoabc_log_data(&r, &payload, &err);
        FUZZ_CHECK(st == IMOABC_OK || st == IMOABC_ERR_CAPACITY);
        if (st == IMOABC_OK) {
            FUZZ_CHECK(ev.datalen == 0 ||
                       memcmp(payload, data + end - ev.datalen, (size_t)ev.datalen) == 0);
        } else {
            FUZZ_CHECK(ev.datalen > 4096 && payload == NULL);
        }
    }
    FUZZ_CHECK(got == 0);
    FUZZ_CHECK(r.events == rounds);
    FUZZ_CHECK(framed + r.skipped_bytes == (int64_t)size);
    FUZZ_CHECK((r.skipped > 0) == (r.skipped_bytes > 0));
    FUZZ_CHECK(r.skipped == 0 || memchr(r.first_skip, '\0', sizeof r.first_skip) != NULL);
    imoabc_log_close(&r);
    remove(path);
    return 0;
}
