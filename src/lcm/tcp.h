/*
 * src/lcm/tcp.h - low-latency settings for an LCM connection over tcpq.
 *
 * Why: the tcpq hub (LCM 1.3's Java TCPService) writes each message as
 * several small unbuffered writes on a socket with Nagle's algorithm on, so
 * every hop waits for the receiver's ACK; with delayed ACKs that is about
 * 40 ms a message. A process that receives and then answers (the daemon's
 * states and wheel commands, the simulator's commands and states) is held
 * to about 20 Hz by it. Immediate ACKs before each read remove the wait,
 * and no Nagle delay on our own writes lets them out at once.
 *
 * Both calls do nothing for other providers (memq, udpm) or a closed
 * connection; nothing is allocated.
 */
#ifndef IMOABC_LCM_TCP_H
#define IMOABC_LCM_TCP_H

#include <lcm/lcm.h>

/* Right after lcm_create: 1 when lc runs over a TCP stream, after turning
 * Nagle's algorithm off on it; 0 otherwise. */
int imoabc_lcm_tcp_attach(lcm_t *lc);

/* Before each lcm_handle or lcm_handle_timeout on a connection that
 * imoabc_lcm_tcp_attach found to be TCP: ask for immediate ACKs (Linux
 * clears this after each ACK, so it is set again every time). */
void imoabc_lcm_tcp_before_read(lcm_t *lc);

#endif /* IMOABC_LCM_TCP_H */
