/*
 * src/lcm/logread.h - reading an LCM log file event by event, in bounded
 * memory, without trusting its lengths.
 *
 * Why not liblcm's lcm_eventlog_read_next_event: it allocates whatever
 * length an event declares (a damaged last event declaring 2 GiB crashed
 * imoabc-render inside it), and it stops without a word at the first
 * damage it cannot frame. This reader checks every event against the file
 * before it allocates anything:
 *
 *   - the sync word 0xEDA1DA01 starts it;
 *   - its channel is 1 to IMOABC_LOG_MAX_CHANNEL bytes with no NUL byte
 *     (LCM's names are C strings), its payload >= 0
 *     bytes, and both end inside the file;
 *   - the file ends where it ends, or the next sync word starts there; when
 *     neither and another sync word lies inside its extent, its lengths are
 *     taken for damage (they would swallow the event that starts there).
 *
 * What fails is skipped up to the next sync word, and counted: one damaged
 * stretch (however many bytes) counts once, with its offset and reason, so
 * a caller reports it. A good event is never dropped for a neighbour's
 * damage: an event is kept whenever its own frame holds. Payloads are read
 * only when asked for, into one buffer of at most max_data bytes, reused
 * from event to event; a payload over it is left unread (ERR_CAPACITY).
 * The log must be a regular file (its size bounds every length).
 */
#ifndef IMOABC_LCM_LOGREAD_H
#define IMOABC_LCM_LOGREAD_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "imoabc/error.h"
#include "imoabc/status.h"

#define IMOABC_LOG_SYNC 0xEDA1DA01u
#define IMOABC_LOG_MAX_CHANNEL 255
#define IMOABC_LOG_HEADER 28 /* sync, event number, time, channel and payload lengths */

/* One event's frame; the payload is read by imoabc_log_data. */
typedef struct {
    int64_t eventnum;
    int64_t timestamp;
    int64_t offset; /* of its sync word in the file */
    int32_t datalen;
    char channel[IMOABC_LOG_MAX_CHANNEL + 1];
} imoabc_log_event_t;

typedef struct {
    FILE *fp;
    const char *path;  /* as given to imoabc_log_open: it names the file in errors */
    int64_t size;      /* of the file, when opened */
    int64_t pos;       /* where the next search starts */
    int64_t data_at;   /* offset of the last event's payload, -1: none */
    int32_t data_len;
    uint8_t *data;     /* the payload buffer, grown up to max_data */
    size_t data_cap, max_data;
    int32_t in_damage; /* the bytes being skipped belong to a counted stretch */
    int64_t events;    /* events framed */
    int64_t skipped;   /* damaged stretches skipped */
    int64_t skipped_bytes;
    int64_t first_skip_at;  /* offset of the first damaged stretch, -1: none */
    char first_skip[128];   /* its reason */
} imoabc_log_reader_t;

/* Errors: every call below that fails fills err (imoabc/error.h; may be
 * NULL) about the log's path, line 0 (the file is binary: a byte offset,
 * when there is one, is in the reason), and leaves it alone when it
 * succeeds. */

/* Open path (a regular file) for reading. path is kept, not copied: it
 * must stay valid until imoabc_log_close. On failure the reader holds no
 * resource and err says what went wrong (IO: cannot be opened, not a
 * regular file), its reason starting "LCM log: " ("LCM log: cannot open:
 * a FIFO (named pipe), not a regular file"). max_data: the largest payload
 * imoabc_log_data reads. */
imoabc_status_t imoabc_log_open(imoabc_log_reader_t *r, const char *path, size_t max_data,
                                imoabc_error_t *err);

/* The next well-framed event: 1 with ev filled, 0 at the end of the file,
 * -1 on a read error (err says so). Damaged bytes before it are skipped
 * and counted in r->skipped. */
int imoabc_log_next(imoabc_log_reader_t *r, imoabc_log_event_t *ev, imoabc_error_t *err);

/* The payload of the event imoabc_log_next returned last: OK with *data
 * (r's buffer, valid until the next call) and its length ev->datalen;
 * CAPACITY when it is over max_data (nothing read), NOMEM, IO; STATE when
 * no event was read. */
imoabc_status_t imoabc_log_data(imoabc_log_reader_t *r, const uint8_t **data,
                                imoabc_error_t *err);

void imoabc_log_close(imoabc_log_reader_t *r);

#endif /* IMOABC_LCM_LOGREAD_H */
