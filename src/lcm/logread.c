/*
 * src/lcm/logread.c - an LCM log read event by event, every length checked
 * against the file before anything is allocated (see logread.h).
 *
 * The file format (LCM's eventlog, big-endian): sync word, event number
 * (int64), timestamp (int64), channel length (int32), payload length
 * (int32), the channel's bytes, the payload's.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "lcm/logread.h"
#include "mapio/file.h"

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

static int64_t be64(const uint8_t *p)
{
    return (int64_t)((uint64_t)be32(p) << 32 | (uint64_t)be32(p + 4));
}

static int seek_to(imoabc_log_reader_t *r, int64_t at)
{
    return fseeko(r->fp, (off_t)at, SEEK_SET);
}

/* The first sync word that starts at or after from and ends by limit: its
 * offset, -1 when there is none, -2 on a read error. */
static int64_t find_sync(imoabc_log_reader_t *r, int64_t from, int64_t limit)
{
    uint32_t w = 0;
    int64_t i;

    if (limit - from < 4 || seek_to(r, from) != 0) {
        return limit - from < 4 ? -1 : -2;
    }
    for (i = from; i < limit; i++) {
        int c = getc(r->fp);
        if (c == EOF) {
            return ferror(r->fp) ? -2 : -1;
        }
        w = w << 8 | (uint32_t)c;
        if (i - from >= 3 && w == IMOABC_LOG_SYNC) {
            return i - 3;
        }
    }
    return -1;
}

/* Does a sync word start at `at`? 1, 0, or -2 on a read error. */
static int sync_at(imoabc_log_reader_t *r, int64_t at)
{
    uint8_t b[4];
    if (r->size - at < 4) {
        return 0;
    }
    if (seek_to(r, at) != 0 || fread(b, 1, 4, r->fp) != 4) {
        return -2;
    }
    return be32(b) == IMOABC_LOG_SYNC;
}

/* Does a whole event frame at s (lengths inside the file, and the file
 * ends or another sync word starts where it ends)? 1, 0, or -2. */
static int frames_at(imoabc_log_reader_t *r, int64_t s)
{
    uint8_t h[IMOABC_LOG_HEADER];
    int64_t end;
    int32_t clen, dlen;

    if (r->size - s < IMOABC_LOG_HEADER) {
        return 0;
    }
    if (seek_to(r, s) != 0 || fread(h, 1, sizeof h, r->fp) != sizeof h) {
        return -2;
    }
    clen = (int32_t)be32(h + 20);
    dlen = (int32_t)be32(h + 24);
    if (be32(h) != IMOABC_LOG_SYNC || clen <= 0 || clen > IMOABC_LOG_MAX_CHANNEL || dlen < 0 ||
        (int64_t)clen + dlen > r->size - s - IMOABC_LOG_HEADER) {
        return 0;
    }
    end = s + IMOABC_LOG_HEADER + clen + dlen;
    return end == r->size ? 1 : sync_at(r, end);
}

/* A damaged stretch starts at `at` (counted once however long it is). */
static void damage(imoabc_log_reader_t *r, int64_t at, const char *fmt, ...)
{
    va_list ap;
    if (r->in_damage) {
        return;
    }
    r->in_damage = 1;
    if (r->skipped++ == 0) {
        r->first_skip_at = at;
        va_start(ap, fmt);
        (void)vsnprintf(r->first_skip, sizeof r->first_skip, fmt, ap);
        va_end(ap);
    }
}

imoabc_status_t imoabc_log_open(imoabc_log_reader_t *r, const char *path, size_t max_data,
                                imoabc_error_t *err)
{
    struct stat st;
    imoabc_error_t why;

    memset(r, 0, sizeof *r);
    r->path = path;
    r->data_at = -1;
    r->first_skip_at = -1;
    r->max_data = max_data;
    r->fp = imoabc_file_open_regular(path, &why);
    if (r->fp == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "LCM log: cannot open: %s",
                                 why.reason);
    }
    if (fstat(fileno(r->fp), &st) != 0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "LCM log: cannot read: %s",
                                strerror(errno));
        imoabc_log_close(r);
        return IMOABC_ERR_IO;
    }
    r->size = (int64_t)st.st_size;
    return IMOABC_OK;
}

/* The event at s, whose sync word is checked: 1 framed (ev filled, r->pos
 * past it), 0 damaged (r->pos one byte on), -1 read error. */
static int frame_at(imoabc_log_reader_t *r, int64_t s, imoabc_log_event_t *ev)
{
    uint8_t h[IMOABC_LOG_HEADER];
    int64_t room, end, inner;
    int32_t clen, dlen;
    int next;

    r->pos = s + 1;
    if (r->size - s < IMOABC_LOG_HEADER) {
        damage(r, s, "an event cut short in its header (%lld bytes left)",
               (long long)(r->size - s));
        return 0;
    }
    if (seek_to(r, s) != 0 || fread(h, 1, sizeof h, r->fp) != sizeof h) {
        return -1;
    }
    clen = (int32_t)be32(h + 20);
    dlen = (int32_t)be32(h + 24);
    room = r->size - s - IMOABC_LOG_HEADER;
    if (clen <= 0 || clen > IMOABC_LOG_MAX_CHANNEL) {
        damage(r, s, "a channel length of %d bytes (1 to %d)", (int)clen,
               IMOABC_LOG_MAX_CHANNEL);
        return 0;
    }
    if (dlen < 0) {
        damage(r, s, "a negative payload length (%d)", (int)dlen);
        return 0;
    }
    if ((int64_t)clen + dlen > room) {
        damage(r, s, "an event of %lld bytes with %lld left in the file",
               (long long)clen + (long long)dlen + IMOABC_LOG_HEADER,
               (long long)room + IMOABC_LOG_HEADER);
        return 0;
    }
    end = s + IMOABC_LOG_HEADER + clen + dlen;
    next = end == r->size ? 1 : sync_at(r, end);
    if (next < 0) {
        return -1;
    }
    if (next == 0) {
        /* Its end is not the start of another event: damage after it, or
         * lengths that swallow an event whose sync word lies inside. Only
         * an inner event that frames whole says the latter (a payload may
         * hold the sync word's bytes by chance). */
        inner = find_sync(r, s + 1, end);
        next = inner >= 0 ? frames_at(r, inner) : (int)inner;
        if (next == -2) {
            return -1;
        }
        if (next == 1) {
            damage(r, s, "an event whose lengths run past the start of the next one");
            return 0;
        }
    }
    if (seek_to(r, s + IMOABC_LOG_HEADER) != 0 ||
        fread(ev->channel, 1, (size_t)clen, r->fp) != (size_t)clen) {
        return -1;
    }
    ev->channel[clen] = '\0';
    if (memchr(ev->channel, '\0', (size_t)clen) != NULL) {
        damage(r, s, "a channel name with a NUL byte"); /* no LCM name has one */
        return 0;
    }
    ev->eventnum = be64(h + 4);
    ev->timestamp = be64(h + 12);
    ev->offset = s;
    ev->datalen = dlen;
    r->data_at = s + IMOABC_LOG_HEADER + clen;
    r->data_len = dlen;
    r->pos = end;
    return 1;
}

int imoabc_log_next(imoabc_log_reader_t *r, imoabc_log_event_t *ev, imoabc_error_t *err)
{
    int64_t s;
    int rc;

    r->data_at = -1;
    if (r->fp == NULL) {
        (void)imoabc_error_fail(err, IMOABC_ERR_STATE, r->path, 0, "log not open");
        return -1;
    }
    /* Each round moves r->pos on by at least one byte: at most size rounds. */
    while (r->pos < r->size) {
        s = find_sync(r, r->pos, r->size);
        if (s == -2) {
            break;
        }
        if (s != r->pos) {
            damage(r, r->pos, "%lld bytes that are no event",
                   (long long)((s < 0 ? r->size : s) - r->pos));
        }
        if (s < 0) {
            r->skipped_bytes += r->size - r->pos;
            r->pos = r->size;
            return 0;
        }
        r->skipped_bytes += s - r->pos;
        rc = frame_at(r, s, ev);
        if (rc < 0) {
            break;
        }
        if (rc == 1) {
            r->in_damage = 0;
            r->events++;
            return 1;
        }
        r->skipped_bytes += 1; /* the damaged event's first byte; the rest on the next round */
    }
    if (r->pos >= r->size) {
        return 0;
    }
    (void)imoabc_error_fail(err, IMOABC_ERR_IO, r->path, 0, "read error at byte %lld: %s",
                            (long long)r->pos,
                            ferror(r->fp) ? strerror(errno) : "the file is shorter than it was");
    return -1;
}

imoabc_status_t imoabc_log_data(imoabc_log_reader_t *r, const uint8_t **data,
                                imoabc_error_t *err)
{
    size_t n;

    *data = NULL;
    if (r->fp == NULL || r->data_at < 0) {
        return imoabc_error_fail(err, IMOABC_ERR_STATE, r->path, 0, "no event read");
    }
    n = (size_t)r->data_len;
    if (n > r->max_data) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, r->path, 0,
                                 "a payload of %lld bytes, over the %lld this reader takes",
                                 (long long)n, (long long)r->max_data);
    }
    if (n + 1 > r->data_cap) {
        uint8_t *p = realloc(r->data, n + 1);
        if (p == NULL) {
            return imoabc_error_fail(err, IMOABC_ERR_NOMEM, r->path, 0,
                                     "out of memory for a payload of %lld bytes", (long long)n);
        }
        r->data = p;
        r->data_cap = n + 1;
    }
    if (seek_to(r, r->data_at) != 0 || fread(r->data, 1, n, r->fp) != n) {
        return imoabc_error_fail(err, IMOABC_ERR_IO, r->path, 0,
                                 "read error in the payload at byte %lld", (long long)r->data_at);
    }
    *data = r->data;
    return IMOABC_OK;
}

void imoabc_log_close(imoabc_log_reader_t *r)
{
    if (r->fp != NULL) {
        (void)fclose(r->fp);
    }
    free(r->data);
    r->fp = NULL;
    r->path = NULL;
    r->data = NULL;
    r->data_cap = 0;
    r->data_at = -1;
}
