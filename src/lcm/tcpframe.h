/*
 * src/lcm/tcpframe.h - our own receive of tcpq messages: one message's
 * memory bounded before its payload is read.
 *
 * Why: LCM 1.3's tcpq receive reads a message's payload length off the
 * socket, grows one buffer to that size and keeps it for the life of the
 * lcm_t: one payload of 256 MiB left the daemon at 267 MB resident,
 * refused only after it had all been read (issue 23, defect 3). The hub
 * sends each message as [u32 type][u32 channel length][channel][u32
 * payload length][payload], big-endian. This reader takes those bytes off
 * the socket itself, as they come (never blocking), into a buffer of fixed
 * capacity given by its owner; once a header is complete the owner says
 * whether the payload is wanted, and a payload that is not (too large, or a
 * channel not served) is read and dropped in small pieces, never stored.
 *
 * It reads the bytes rather than peek at them: data left unread in the
 * socket keeps Linux from acknowledging it, and the hub (Nagle's algorithm
 * on) waits for that acknowledgement before it sends the rest of the
 * frame, 40 ms a message.
 *
 * liblcm still subscribes (it tells the hub the channels) and publishes;
 * its lcm_handle is not called on a connection read this way. Nothing is
 * allocated here: the owner gives the payload buffer.
 */
#ifndef IMOABC_LCM_TCPFRAME_H
#define IMOABC_LCM_TCPFRAME_H

#include <stddef.h>
#include <stdint.h>

/* Longest channel name taken; a frame naming a longer one is no frame of a
 * hub we subscribed to (our channels are short): the stream is broken. */
#define IMOABC_LCM_TCPFRAME_MAX_CHANNEL 255

typedef enum {
    IMOABC_LCM_FRAME_MORE = 0, /* all there was is read; the frame goes on */
    IMOABC_LCM_FRAME_HEADER,   /* a header is complete: channel, len; set want */
    IMOABC_LCM_FRAME_DONE,     /* the frame is complete (its payload in buf when wanted) */
    IMOABC_LCM_FRAME_BROKEN    /* the connection closed or failed, or a header no hub sends */
} imoabc_lcm_frame_t;

typedef struct {
    /* ---- set by the owner ---- */
    unsigned char *buf;  /* payload storage */
    size_t cap;          /* its bytes */
    int want;            /* after HEADER: 1 keep the payload in buf (len <= cap), 0 drop it */
    /* ---- the frame being read ---- */
    unsigned char hdr[12 + IMOABC_LCM_TCPFRAME_MAX_CHANNEL];
    size_t hdr_got, hdr_need; /* header bytes read; needed (8, then 12 + channel length) */
    int have_header;
    char channel[IMOABC_LCM_TCPFRAME_MAX_CHANNEL + 1];
    uint32_t len;        /* payload bytes */
    uint32_t got;        /* payload bytes read (kept or dropped) */
} imoabc_lcm_tcpframe_t;

/* A reader at the start of a frame (a new connection), storing payloads in
 * buf (cap bytes). */
void imoabc_lcm_tcpframe_init(imoabc_lcm_tcpframe_t *r, unsigned char *buf, size_t cap);

/* Start on the next frame (after DONE, or on a new connection). */
void imoabc_lcm_tcpframe_reset(imoabc_lcm_tcpframe_t *r);

/* Read what fd has now, without waiting, up to the next event: HEADER
 * (decide r->want, then call again), DONE (use the payload, then reset),
 * MORE (nothing more there yet) or BROKEN. At most 1 MiB is read a call. */
imoabc_lcm_frame_t imoabc_lcm_tcpframe_read(imoabc_lcm_tcpframe_t *r, int fd);

/* Wait up to timeout_ms for fd to be readable: 1 readable, 0 not, -1 error. */
int imoabc_lcm_tcpframe_wait(int fd, int timeout_ms);

#endif /* IMOABC_LCM_TCPFRAME_H */
