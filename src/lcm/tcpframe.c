/* tcpframe.c - our own receive of tcpq messages (tcpframe.h). */
#include "lcm/tcpframe.h"

#include <errno.h>
#include <poll.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>

/* Reads of at most this much a call of imoabc_lcm_tcpframe_read. */
#define READS_PER_CALL 64

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

void imoabc_lcm_tcpframe_init(imoabc_lcm_tcpframe_t *r, unsigned char *buf, size_t cap)
{
    memset(r, 0, sizeof *r);
    r->buf = buf;
    r->cap = cap;
    imoabc_lcm_tcpframe_reset(r);
}

void imoabc_lcm_tcpframe_reset(imoabc_lcm_tcpframe_t *r)
{
    r->hdr_got = 0;
    r->hdr_need = 8;
    r->have_header = 0;
    r->want = 0;
    r->channel[0] = '\0';
    r->len = 0;
    r->got = 0;
}

/* One non-blocking read: > 0 bytes, 0 none there now, -1 closed or failed. */
static ssize_t read_some(int fd, void *p, size_t n)
{
    ssize_t k;

    do {
        k = recv(fd, p, n, MSG_DONTWAIT);
    } while (k < 0 && errno == EINTR);
    if (k < 0) {
        return errno == EAGAIN || errno == EWOULDBLOCK ? 0 : -1;
    }
    return k == 0 ? -1 : k; /* 0: the hub closed the connection */
}

/* The header bytes read so far are complete: the channel and length. */
static imoabc_lcm_frame_t header_step(imoabc_lcm_tcpframe_t *r)
{
    uint32_t ch_len;

    if (r->hdr_need == 8) {
        ch_len = be32(r->hdr + 4);
        if (ch_len > IMOABC_LCM_TCPFRAME_MAX_CHANNEL) {
            return IMOABC_LCM_FRAME_BROKEN;
        }
        r->hdr_need = 12u + ch_len;
        return IMOABC_LCM_FRAME_MORE;
    }
    ch_len = (uint32_t)(r->hdr_need - 12u);
    memcpy(r->channel, r->hdr + 8, ch_len);
    r->channel[ch_len] = '\0';
    r->len = be32(r->hdr + 8 + ch_len);
    r->have_header = 1;
    r->want = 0;
    return IMOABC_LCM_FRAME_HEADER;
}

imoabc_lcm_frame_t imoabc_lcm_tcpframe_read(imoabc_lcm_tcpframe_t *r, int fd)
{
    unsigned char scratch[16384];
    int k;

    for (k = 0; k < READS_PER_CALL; k++) {
        ssize_t n;
        if (!r->have_header) {
            n = read_some(fd, r->hdr + r->hdr_got, r->hdr_need - r->hdr_got);
            if (n < 0) {
                return IMOABC_LCM_FRAME_BROKEN;
            }
            if (n == 0) {
                return IMOABC_LCM_FRAME_MORE;
            }
            r->hdr_got += (size_t)n;
            if (r->hdr_got == r->hdr_need) {
                imoabc_lcm_frame_t e = header_step(r);
                if (e != IMOABC_LCM_FRAME_MORE) {
                    return e;
                }
            }
            continue;
        }
        if (r->got == r->len) {
            return IMOABC_LCM_FRAME_DONE;
        }
        if (r->want && r->len <= r->cap) {
            n = read_some(fd, r->buf + r->got, (size_t)(r->len - r->got));
        } else {
            size_t left = (size_t)(r->len - r->got);
            r->want = 0;
            n = read_some(fd, scratch, left < sizeof scratch ? left : sizeof scratch);
        }
        if (n < 0) {
            return IMOABC_LCM_FRAME_BROKEN;
        }
        if (n == 0) {
            return IMOABC_LCM_FRAME_MORE;
        }
        r->got += (uint32_t)n;
    }
    return r->have_header && r->got == r->len ? IMOABC_LCM_FRAME_DONE : IMOABC_LCM_FRAME_MORE;
}

int imoabc_lcm_tcpframe_wait(int fd, int timeout_ms)
{
    struct pollfd p;
    int rc;

    p.fd = fd;
    p.events = POLLIN;
    p.revents = 0;
    do {
        rc = poll(&p, 1, timeout_ms < 0 ? 0 : timeout_ms);
    } while (rc < 0 && errno == EINTR);
    if (rc < 0) {
        return -1;
    }
    return rc > 0 ? 1 : 0;
}
