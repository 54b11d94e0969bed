/*
 * src/lcm/hub.h - the link to the LCM hub: the lcm_t, the subscriptions on
 * it, raw publishing, the tcpq latency settings (tcp.h), and telling when
 * the connection is broken.
 *
 * Why: over tcpq, LCM 1.3 never reconnects by itself, aborts inside
 * lcm_handle_timeout when the fileno is -1, and a client created with no hub
 * still "succeeds" (fileno -1, every publish -1). The link never calls
 * lcm_handle_timeout on a fileno of -1 and marks itself broken at the first
 * failed handle or publish; its owner then detaches, destroys the lcm_t and
 * creates a new one, waiting between attempts as imoabc_lcm_backoff_t says.
 *
 * Use: imoabc_lcm_hub_init once with the handler that gets every received
 * payload (raw bytes; the receiver checks them), then _attach / _detach
 * around each lcm_t. The caller owns the lcm_t and destroys it after
 * _detach. The link must not move while attached (LCM holds its address).
 *
 * Memory: only the receive buffer of imoabc_lcm_hub_reserve (LCM allocates
 * in lcm_subscribe, and when it queues and delivers; read by liblcm, tcpq
 * keeps one buffer as large as the largest payload it has read, whatever
 * its size). Threading: one thread.
 */
#ifndef IMOABC_LCM_HUB_H
#define IMOABC_LCM_HUB_H

#include <stddef.h>
#include <stdint.h>

#include <lcm/lcm.h>

#include "lcm/tcpframe.h"

/* Subscriptions one link holds at most. */
#define IMOABC_LCM_HUB_MAX_SUBS 8

/* Gets every payload received on a subscribed channel. */
typedef void (*imoabc_lcm_hub_handler_t)(void *user, const char *channel, const void *data,
                                         size_t len);

/* Told of a payload refused unread for its size: its channel and length. */
typedef void (*imoabc_lcm_hub_oversized_t)(void *user, const char *channel, size_t len);

/* One subscription: a channel (a string that outlives the link), how many
 * messages LCM keeps queued for it (0: LCM's default, 30), and the largest
 * payload taken on it over tcpq once the link has a receive buffer
 * (imoabc_lcm_hub_reserve; 0: as large as that buffer). A larger one is
 * dropped as it arrives, never stored (tcpframe.h), and the owner told
 * (imoabc_lcm_hub_on_oversized); other providers (memq) are not bounded. */
typedef struct {
    const char *channel;
    int queue_capacity;
    size_t max_payload;
} imoabc_lcm_hub_sub_t;

typedef struct {
    lcm_t *lc;                 /* NULL: detached */
    lcm_subscription_t *sub[IMOABC_LCM_HUB_MAX_SUBS];
    int sub_count;
    imoabc_lcm_hub_handler_t handler;
    void *user;
    int broken;                /* a publish or handle failed: recreate the lcm_t */
    int tcp;                   /* the provider's fileno is a TCP stream (tcpq) */
    int64_t publish_errors;    /* failed publishes, over every lcm_t */
    /* ---- our own receive over tcpq (tcpframe.h), with a buffer ---- */
    const char *channel[IMOABC_LCM_HUB_MAX_SUBS];
    size_t max_payload[IMOABC_LCM_HUB_MAX_SUBS];
    unsigned char *rbuf;       /* payload storage, imoabc_lcm_hub_reserve; NULL: liblcm reads */
    size_t rcap;
    imoabc_lcm_tcpframe_t rd;  /* the frame being read */
    int64_t skipped;           /* payloads dropped for their size, over every lcm_t */
    imoabc_lcm_hub_oversized_t oversized;
} imoabc_lcm_hub_t;

/* A detached link whose payloads go to handler(user, ...). */
void imoabc_lcm_hub_init(imoabc_lcm_hub_t *hub, imoabc_lcm_hub_handler_t handler, void *user);

/* Who is told of a payload refused for its size (NULL: nobody). */
void imoabc_lcm_hub_on_oversized(imoabc_lcm_hub_t *hub, imoabc_lcm_hub_oversized_t fn);

/* Over tcpq, read messages ourselves into a buffer of cap bytes, allocated
 * here once (before the first attach), so that no payload larger than cap
 * or its channel's bound is ever stored. 0, or -1 out of memory. */
int imoabc_lcm_hub_reserve(imoabc_lcm_hub_t *hub, size_t cap);

/* Free what imoabc_lcm_hub_reserve allocated (detach first). */
void imoabc_lcm_hub_free(imoabc_lcm_hub_t *hub);

/* Detach from any previous lcm_t, then subscribe on lc to subs[0..count)
 * (count <= IMOABC_LCM_HUB_MAX_SUBS), in order; then the tcpq settings and
 * the queue capacities. Returns 0, or -1 when a subscription failed (the
 * link is then detached) or the arguments are unusable. */
int imoabc_lcm_hub_attach(imoabc_lcm_hub_t *hub, lcm_t *lc, const imoabc_lcm_hub_sub_t *subs,
                          int count);

/* Unsubscribe and forget the lcm_t (before the caller destroys it). A
 * broken mark stays until the next attach. */
void imoabc_lcm_hub_detach(imoabc_lcm_hub_t *hub);

/* 1 while an lcm_t is attached. */
int imoabc_lcm_hub_attached(const imoabc_lcm_hub_t *hub);

/* 1 when the connection cannot be used: marked broken, or attached with a
 * fileno of -1 (a tcpq client with no hub). */
int imoabc_lcm_hub_lost(const imoabc_lcm_hub_t *hub);

/* Handle at most one message, waiting up to timeout_ms (0: only what is
 * already there). Returns > 0 handled, 0 timeout, -1 lost (fileno -1 or a
 * handle error: the link is then marked broken). Attached links only.
 * Over tcpq with a receive buffer the link reads the frames itself: a
 * payload within its channel's bound goes to the handler, a larger one is
 * dropped as it arrives (over this and the next calls), the owner told
 * once, when its header is read. */
int imoabc_lcm_hub_handle(imoabc_lcm_hub_t *hub, int timeout_ms);

/* Publish len bytes (already encoded) on channel. Nothing when detached or
 * len <= 0; a failure is counted and marks the link broken. */
void imoabc_lcm_hub_publish(imoabc_lcm_hub_t *hub, const char *channel, const void *buf,
                            int len);

#endif /* IMOABC_LCM_HUB_H */
