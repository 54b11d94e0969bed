/*
 * test_lcm_logread.c - the LCM log reader (src/lcm/logread.h) on clean and
 * damaged logs: it reads what liblcm writes, allocates nothing a length
 * claims before checking it against the file (a last event declaring
 * 2 GiB used to crash imoabc-render inside liblcm), skips every damaged
 * stretch with a count, and keeps every event whose own frame holds.
 * Every file is made in a folder of its own, removed at the end.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>
#include <lcm/eventlog.h>

#include "lcm/logread.h"

static char g_dir[64];
static char g_path[128];

/* A log under construction, in memory. */
typedef struct {
    uint8_t b[1 << 16];
    size_t n;
    size_t at[16]; /* where event k starts */
    int count;
} buf_t;

static void put32(buf_t *b, uint32_t v)
{
    b->b[b->n++] = (uint8_t)(v >> 24);
    b->b[b->n++] = (uint8_t)(v >> 16);
    b->b[b->n++] = (uint8_t)(v >> 8);
    b->b[b->n++] = (uint8_t)v;
}

/* An event on channel ch whose payload is len bytes of value fill. */
static void event(buf_t *b, int64_t num, const char *ch, size_t len, uint8_t fill)
{
    size_t c = strlen(ch);
    b->at[b->count++] = b->n;
    put32(b, IMOABC_LOG_SYNC);
    put32(b, (uint32_t)((uint64_t)num >> 32));
    put32(b, (uint32_t)num);
    put32(b, 0);
    put32(b, (uint32_t)(1000 * num));
    put32(b, (uint32_t)c);
    put32(b, (uint32_t)len);
    memcpy(b->b + b->n, ch, c);
    b->n += c;
    memset(b->b + b->n, fill, len);
    b->n += len;
}

static void garbage(buf_t *b, size_t len, uint8_t fill)
{
    memset(b->b + b->n, fill, len);
    b->n += len;
}

/* Overwrite the big-endian word at offset off. */
static void poke32(buf_t *b, size_t off, uint32_t v)
{
    b->b[off] = (uint8_t)(v >> 24);
    b->b[off + 1] = (uint8_t)(v >> 16);
    b->b[off + 2] = (uint8_t)(v >> 8);
    b->b[off + 3] = (uint8_t)v;
}

static void save(const buf_t *b, size_t len)
{
    FILE *f = fopen(g_path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(b->b, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
}

/* Reads g_path: the event numbers read into nums (at most 16), their count
 * returned; *skipped the damaged stretches; every payload is read and
 * checked to hold its fill (the event number). */
static int read_all(int64_t *nums, int64_t *skipped, imoabc_log_reader_t *out)
{
    imoabc_log_reader_t r;
    imoabc_log_event_t ev;
    const uint8_t *data;
    imoabc_error_t err;
    int n = 0, got, i;

    assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
    while ((got = imoabc_log_next(&r, &ev, &err)) == 1) {
        assert_true(n < 16);
        nums[n++] = ev.eventnum;
        assert_int_equal(imoabc_log_data(&r, &data, &err), IMOABC_OK);
        for (i = 0; i < ev.datalen; i++) {
            assert_int_equal(data[i], (uint8_t)ev.eventnum);
        }
    }
    assert_int_equal(got, 0);
    *skipped = r.skipped;
    if (out != NULL) {
        *out = r;
        out->fp = NULL;
        out->data = NULL;
    }
    imoabc_log_close(&r);
    return n;
}

static void three(buf_t *b)
{
    memset(b, 0, sizeof *b);
    event(b, 1, "IMOABC_MAP", 40, 1);
    event(b, 2, "IMOABC_ROBOT_STATE", 30, 2);
    event(b, 3, "IMOABC_PARETO_SET", 50, 3);
}

static void expect(const int64_t *nums, int n, const int64_t *want, int wn)
{
    int i;
    assert_int_equal(n, wn);
    for (i = 0; i < n; i++) {
        assert_int_equal(nums[i], want[i]);
    }
}

/* What liblcm writes reads back event for event. */
static void test_reads_liblcm_logs(void **state)
{
    lcm_eventlog_t *log = lcm_eventlog_create(g_path, "w");
    lcm_eventlog_event_t e;
    imoabc_log_reader_t r;
    imoabc_log_event_t ev;
    const uint8_t *data;
    uint8_t payload[100];
    imoabc_error_t err;
    int k;
    (void)state;

    assert_non_null(log);
    for (k = 0; k < 5; k++) {
        memset(&e, 0, sizeof e);
        memset(payload, k, sizeof payload);
        e.timestamp = 100 + k;
        e.channel = (char *)"CHAN";
        e.channellen = 4;
        e.data = payload;
        e.datalen = 20 * k;
        assert_int_equal(lcm_eventlog_write_event(log, &e), 0);
    }
    lcm_eventlog_destroy(log);
    assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
    for (k = 0; k < 5; k++) {
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 1);
        assert_string_equal(ev.channel, "CHAN");
        assert_int_equal(ev.timestamp, 100 + k);
        assert_int_equal(ev.datalen, 20 * k);
        assert_int_equal(imoabc_log_data(&r, &data, &err), IMOABC_OK);
        assert_true(ev.datalen == 0 || data[ev.datalen - 1] == k);
    }
    assert_int_equal(imoabc_log_next(&r, &ev, &err), 0);
    assert_int_equal(r.skipped, 0);
    assert_int_equal(r.skipped_bytes, 0);
    imoabc_log_close(&r);
}

/* A last event declaring 2 GiB (liblcm allocated it and crashed), one
 * declaring a negative length, an event cut short at the end: each a
 * counted skip, the events before kept, nothing allocated for the claim. */
static void test_lengths_checked_against_the_file(void **state)
{
    static buf_t b;
    static const int64_t w12[] = {1, 2}, w13[] = {1, 3};
    imoabc_log_reader_t r;
    int64_t nums[16], skipped;
    int n;
    (void)state;

    three(&b);
    poke32(&b, b.at[2] + 24, 0x7fffffffu);
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w12, 2);
    assert_int_equal(skipped, 1);
    assert_int_equal(r.first_skip_at, (int64_t)b.at[2]);
    assert_non_null(strstr(r.first_skip, "left in the file"));
    assert_true(r.data_cap <= 4096 + 1);

    three(&b);
    poke32(&b, b.at[1] + 24, 0xfffffff0u);
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w13, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "negative payload length"));

    three(&b);
    poke32(&b, b.at[1] + 20, 0xffffffffu); /* channel length -1 */
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w13, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "channel length of -1"));

    /* A NUL inside a channel name (found by the fuzz target): no LCM name
     * has one, and "IMOABC_MAP\0x" would pass for the map's channel. */
    three(&b);
    b.b[b.at[1] + IMOABC_LOG_HEADER + 3] = 0;
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w13, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "NUL"));

    three(&b);
    save(&b, b.n - 20); /* the logger stopped mid-event */
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w12, 2);
    assert_int_equal(skipped, 1);
    assert_int_equal(r.skipped_bytes, (int64_t)(b.n - 20 - b.at[2]));
    save(&b, b.at[2] + 10); /* ... or mid-header */
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w12, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "header"));
}

/* A bad sync word, garbage between events, lengths that swallow the next
 * event: the damage is skipped up to the next sync word, counted once, and
 * every event whose own frame holds is read. */
static void test_damage_skipped_good_events_kept(void **state)
{
    static buf_t b;
    static const int64_t w13[] = {1, 3}, w123[] = {1, 2, 3}, w23[] = {2, 3};
    imoabc_log_reader_t r;
    int64_t nums[16], skipped;
    int n;
    (void)state;

    three(&b);
    poke32(&b, b.at[1], 0xdeadbeefu);
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w13, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "no event"));
    assert_int_equal(r.skipped_bytes, (int64_t)(b.at[2] - b.at[1]));

    /* Garbage between events 1 and 2, and after the last. */
    memset(&b, 0, sizeof b);
    event(&b, 1, "A", 10, 1);
    garbage(&b, 37, 0xee);
    event(&b, 2, "B", 10, 2);
    event(&b, 3, "C", 10, 3);
    garbage(&b, 5, 0xed);
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w123, 3);
    assert_int_equal(skipped, 2);
    assert_int_equal(r.skipped_bytes, 42);

    /* Event 1 claims 20 bytes more: it would swallow event 2's sync word. */
    three(&b);
    poke32(&b, b.at[0] + 24, 60);
    save(&b, b.n);
    n = read_all(nums, &skipped, &r);
    expect(nums, n, w23, 2);
    assert_int_equal(skipped, 1);
    assert_non_null(strstr(r.first_skip, "next one"));

    /* A payload that holds the sync word's bytes is still one event. */
    memset(&b, 0, sizeof b);
    event(&b, 1, "A", 16, 1);
    poke32(&b, b.n - 8, IMOABC_LOG_SYNC);
    event(&b, 2, "B", 8, 2);
    save(&b, b.n);
    {
        imoabc_log_event_t ev;
        imoabc_error_t err;
        assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 1);
        assert_int_equal(ev.eventnum, 1);
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 1);
        assert_int_equal(ev.eventnum, 2);
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 0);
        assert_int_equal(r.skipped, 0);
        imoabc_log_close(&r);
    }
    /* ... and so when damage follows it: the sync word inside frames no
     * event, so the event is kept and the garbage after it skipped. */
    b.n = b.at[1]; /* drop event 2 */
    garbage(&b, 30, 0x11);
    save(&b, b.n);
    {
        imoabc_log_event_t ev;
        imoabc_error_t err;
        assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 1);
        assert_int_equal(ev.eventnum, 1);
        assert_int_equal(imoabc_log_next(&r, &ev, &err), 0);
        assert_int_equal(r.skipped, 1);
        assert_int_equal(r.skipped_bytes, 30);
        imoabc_log_close(&r);
    }
}

/* Random damage between good events: every good event is read, whatever
 * the garbage (no sync word in it), and nothing is read twice. */
static void test_random_garbage(void **state)
{
    static buf_t b;
    int64_t nums[16], skipped;
    uint32_t seed = 12345;
    int trial, k, n;
    (void)state;

    for (trial = 0; trial < 300; trial++) {
        memset(&b, 0, sizeof b);
        for (k = 0; k < 8; k++) {
            size_t g, i;
            seed = seed * 1103515245u + 12345u;
            g = (seed >> 16) % 64;
            for (i = 0; i < g; i++) {
                seed = seed * 1103515245u + 12345u;
                b.b[b.n++] = (uint8_t)(seed >> 16) & 0x7f; /* never 0xED: no sync word */
            }
            seed = seed * 1103515245u + 12345u;
            event(&b, k + 1, "CH", (seed >> 16) % 200, (uint8_t)(k + 1));
        }
        save(&b, b.n);
        n = read_all(nums, &skipped, NULL);
        assert_int_equal(n, 8);
        for (k = 0; k < 8; k++) {
            assert_int_equal(nums[k], k + 1);
        }
        assert_true(skipped <= 8);
    }
}

/* What is not a regular file is refused, a payload over the reader's
 * bound is left unread, an empty log has no event. */
static void test_refusals(void **state)
{
    static buf_t b;
    imoabc_log_reader_t r;
    imoabc_log_event_t ev;
    const uint8_t *data;
    char fifo[128];
    imoabc_error_t err;
    (void)state;

    (void)snprintf(fifo, sizeof fifo, "%s/fifo.lcmlog", g_dir);
    assert_int_equal(mkfifo(fifo, 0644), 0);
    (void)alarm(20);
    assert_int_equal(imoabc_log_open(&r, fifo, 4096, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "FIFO"));
    assert_string_equal(err.file, fifo); /* the reader names its file */
    (void)alarm(0);
    assert_int_equal(unlink(fifo), 0);
    assert_int_equal(imoabc_log_open(&r, g_dir, 4096, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "directory"));
    assert_int_equal(imoabc_log_open(&r, "/dev/zero", 4096, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "character device"));

    memset(&b, 0, sizeof b);
    event(&b, 1, "BIG", 5000, 1);
    save(&b, b.n);
    assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
    assert_int_equal(imoabc_log_next(&r, &ev, &err), 1);
    assert_int_equal(imoabc_log_data(&r, &data, &err), IMOABC_ERR_CAPACITY);
    assert_null(data);
    assert_int_equal(imoabc_log_next(&r, &ev, &err), 0);
    imoabc_log_close(&r);

    save(&b, 0);
    assert_int_equal(imoabc_log_open(&r, g_path, 4096, &err), IMOABC_OK);
    assert_int_equal(imoabc_log_next(&r, &ev, &err), 0);
    assert_int_equal(r.skipped, 0);
    imoabc_log_close(&r);
}

static int setup(void **state)
{
    (void)state;
    (void)snprintf(g_dir, sizeof g_dir, "/tmp/imoabc-logread-XXXXXX");
    if (mkdtemp(g_dir) == NULL) {
        return -1;
    }
    (void)snprintf(g_path, sizeof g_path, "%s/test.lcmlog", g_dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    (void)unlink(g_path);
    return rmdir(g_dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reads_liblcm_logs),
        cmocka_unit_test(test_lengths_checked_against_the_file),
        cmocka_unit_test(test_damage_skipped_good_events_kept),
        cmocka_unit_test(test_random_garbage),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
