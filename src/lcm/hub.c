/* hub.c - the link to the LCM hub (hub.h). */
#include "lcm/hub.h"

#include <stdlib.h>
#include <string.h>

#include "lcm/clock.h"
#include "lcm/tcp.h"
#include "lcm/tcpframe.h"

static void raw_handler(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    imoabc_lcm_hub_t *hub = (imoabc_lcm_hub_t *)user;
    hub->handler(hub->user, channel, rbuf->data, (size_t)rbuf->data_size);
}

void imoabc_lcm_hub_init(imoabc_lcm_hub_t *hub, imoabc_lcm_hub_handler_t handler, void *user)
{
    memset(hub, 0, sizeof *hub);
    hub->handler = handler;
    hub->user = user;
}

void imoabc_lcm_hub_on_oversized(imoabc_lcm_hub_t *hub, imoabc_lcm_hub_oversized_t fn)
{
    hub->oversized = fn;
}

int imoabc_lcm_hub_reserve(imoabc_lcm_hub_t *hub, size_t cap)
{
    imoabc_lcm_hub_free(hub);
    hub->rbuf = (unsigned char *)malloc(cap > 0 ? cap : 1);
    if (hub->rbuf == NULL) {
        return -1;
    }
    hub->rcap = cap;
    imoabc_lcm_tcpframe_init(&hub->rd, hub->rbuf, hub->rcap);
    return 0;
}

void imoabc_lcm_hub_free(imoabc_lcm_hub_t *hub)
{
    free(hub->rbuf);
    hub->rbuf = NULL;
    hub->rcap = 0;
}

int imoabc_lcm_hub_attach(imoabc_lcm_hub_t *hub, lcm_t *lc, const imoabc_lcm_hub_sub_t *subs,
                          int count)
{
    int i;

    if (hub == NULL || lc == NULL || hub->handler == NULL || subs == NULL || count < 0 ||
        count > IMOABC_LCM_HUB_MAX_SUBS) {
        return -1;
    }
    imoabc_lcm_hub_detach(hub);
    hub->lc = lc;
    hub->broken = 0;
    imoabc_lcm_tcpframe_reset(&hub->rd); /* a new connection starts on a frame */
    for (i = 0; i < count; i++) {
        hub->sub[i] = lcm_subscribe(lc, subs[i].channel, raw_handler, hub);
        hub->channel[i] = subs[i].channel;
        hub->max_payload[i] = subs[i].max_payload;
    }
    hub->sub_count = count;
    for (i = 0; i < count; i++) {
        if (hub->sub[i] == NULL) {
            imoabc_lcm_hub_detach(hub);
            return -1;
        }
    }
    /* Low-latency tcpq: no Nagle on our writes, immediate ACKs before reads. */
    hub->tcp = imoabc_lcm_tcp_attach(lc);
    for (i = 0; i < count; i++) {
        if (subs[i].queue_capacity > 0) {
            (void)lcm_subscription_set_queue_capacity(hub->sub[i], subs[i].queue_capacity);
        }
    }
    return 0;
}

void imoabc_lcm_hub_detach(imoabc_lcm_hub_t *hub)
{
    int i;

    if (hub == NULL || hub->lc == NULL) {
        return;
    }
    for (i = 0; i < hub->sub_count; i++) {
        if (hub->sub[i] != NULL) {
            lcm_unsubscribe(hub->lc, hub->sub[i]);
        }
        hub->sub[i] = NULL;
    }
    hub->sub_count = 0;
    hub->lc = NULL;
    hub->tcp = 0;
}

int imoabc_lcm_hub_attached(const imoabc_lcm_hub_t *hub)
{
    return hub->lc != NULL;
}

int imoabc_lcm_hub_lost(const imoabc_lcm_hub_t *hub)
{
    return hub->broken || (hub->lc != NULL && lcm_get_fileno(hub->lc) < 0);
}

/* The subscription of channel, -1 for none. */
static int sub_of(const imoabc_lcm_hub_t *hub, const char *channel)
{
    int i;

    for (i = 0; i < hub->sub_count; i++) {
        if (hub->channel[i] != NULL && strcmp(hub->channel[i], channel) == 0) {
            return i;
        }
    }
    return -1;
}

/* A header is read: keep the payload when it is for a channel served and
 * within its bound and the buffer; else drop it, and tell the owner when
 * the channel is served (the size is the reason). */
static void decide(imoabc_lcm_hub_t *hub)
{
    imoabc_lcm_tcpframe_t *r = &hub->rd;
    int i = sub_of(hub, r->channel);
    size_t max = i >= 0 && hub->max_payload[i] > 0 && hub->max_payload[i] < hub->rcap
                     ? hub->max_payload[i]
                     : hub->rcap;

    r->want = i >= 0 && (size_t)r->len <= max;
    if (i >= 0 && !r->want) {
        hub->skipped++;
        if (hub->oversized != NULL) {
            hub->oversized(hub->user, r->channel, (size_t)r->len);
        }
    }
}

/* Over tcpq with a receive buffer: the next frame, read by us (tcpframe.h).
 * At most 1000 passes (each reads up to 1 MiB, or waits), never past
 * timeout_ms. Returns 1 when a frame ended (handled or dropped). */
static int handle_own(imoabc_lcm_hub_t *hub, int timeout_ms)
{
    int fd = lcm_get_fileno(hub->lc), pass, w;
    int64_t end = imoabc_lcm_mono_us() + (int64_t)timeout_ms * 1000, left_us;

    for (pass = 0; pass < 1000; pass++) {
        switch (imoabc_lcm_tcpframe_read(&hub->rd, fd)) {
        case IMOABC_LCM_FRAME_BROKEN: return -1;
        case IMOABC_LCM_FRAME_HEADER: decide(hub); continue;
        case IMOABC_LCM_FRAME_DONE:
            if (hub->rd.want) {
                hub->handler(hub->user, hub->rd.channel, hub->rd.buf, (size_t)hub->rd.len);
            }
            imoabc_lcm_tcpframe_reset(&hub->rd);
            return 1;
        default: break;
        }
        left_us = end - imoabc_lcm_mono_us();
        if (left_us <= 0) {
            return 0;
        }
        imoabc_lcm_tcp_before_read(hub->lc);
        w = imoabc_lcm_tcpframe_wait(fd, (int)((left_us + 999) / 1000));
        if (w <= 0) {
            return w;
        }
    }
    return 0;
}

int imoabc_lcm_hub_handle(imoabc_lcm_hub_t *hub, int timeout_ms)
{
    int rc = -1;

    /* LCM aborts in lcm_handle_timeout on a fileno of -1: never call it so. */
    if (hub->lc != NULL && lcm_get_fileno(hub->lc) >= 0) {
        if (hub->tcp && hub->rbuf != NULL) {
            rc = handle_own(hub, timeout_ms);
        } else {
            if (hub->tcp) {
                imoabc_lcm_tcp_before_read(hub->lc);
            }
            rc = lcm_handle_timeout(hub->lc, timeout_ms);
        }
    }
    if (rc < 0) {
        hub->broken = 1;
        return -1;
    }
    return rc;
}

void imoabc_lcm_hub_publish(imoabc_lcm_hub_t *hub, const char *channel, const void *buf,
                            int len)
{
    if (hub->lc == NULL || len <= 0) {
        return;
    }
    if (lcm_publish(hub->lc, channel, buf, (unsigned int)len) < 0) {
        hub->publish_errors++;
        hub->broken = 1;
    }
}
