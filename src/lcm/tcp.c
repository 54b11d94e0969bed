/* tcp.c - low-latency settings for an LCM connection over tcpq (tcp.h). */
/* TCP_QUICKACK is a Linux extension outside POSIX. */
#define _DEFAULT_SOURCE 1

#include "lcm/tcp.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

int imoabc_lcm_tcp_attach(lcm_t *lc)
{
    int fd = lc != NULL ? lcm_get_fileno(lc) : -1, type = 0, one = 1;
    socklen_t len = sizeof type;

    if (fd < 0 || getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) != 0 ||
        type != SOCK_STREAM) {
        return 0;
    }
    (void)setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    imoabc_lcm_tcp_before_read(lc);
    return 1;
}

void imoabc_lcm_tcp_before_read(lcm_t *lc)
{
#ifdef TCP_QUICKACK
    int fd = lc != NULL ? lcm_get_fileno(lc) : -1, one = 1;

    if (fd >= 0) {
        (void)setsockopt(fd, IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
    }
#else
    (void)lc;
#endif
}
