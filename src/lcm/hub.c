/* hub.c - the link to the LCM hub (hub.h). */
#include "lcm/hub.h"

#include <string.h>

#include "lcm/tcp.h"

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
    for (i = 0; i < count; i++) {
        hub->sub[i] = lcm_subscribe(lc, subs[i].channel, raw_handler, hub);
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

int imoabc_lcm_hub_handle(imoabc_lcm_hub_t *hub, int timeout_ms)
{
    int rc = -1;

    /* LCM aborts in lcm_handle_timeout on a fileno of -1: never call it so. */
    if (hub->lc != NULL && lcm_get_fileno(hub->lc) >= 0) {
        if (hub->tcp) {
            imoabc_lcm_tcp_before_read(hub->lc);
        }
        rc = lcm_handle_timeout(hub->lc, timeout_ms);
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
