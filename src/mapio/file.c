/*
 * mapio/file.c - opening an input file only when it is a regular file.
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mapio/file.h"

const char *imoabc_file_kind(mode_t mode)
{
    if (S_ISREG(mode)) {
        return NULL;
    }
    if (S_ISDIR(mode)) {
        return "a directory";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO (named pipe)";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a regular file";
}

static FILE *refuse(int fd, mode_t mode, const char *path, imoabc_error_t *err)
{
    const char *kind = imoabc_file_kind(mode);
    (void)imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "%s%s", kind,
                            strcmp(kind, "not a regular file") == 0 ? "" : ", not a regular file");
    if (fd >= 0) {
        (void)close(fd);
    }
    return NULL;
}

static FILE *failed(int fd, int errnum, const char *path, imoabc_error_t *err)
{
    (void)imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "%s", strerror(errnum));
    if (fd >= 0) {
        (void)close(fd);
    }
    return NULL;
}

FILE *imoabc_file_open_regular(const char *path, imoabc_error_t *err)
{
    struct stat st;
    FILE *fp;
    int fd, flags;

    /* A look at the name first, so that a device is not even opened (some
     * act on open); the descriptor's own type below is what counts. */
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        return refuse(-1, st.st_mode, path, err);
    }
    fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        return failed(-1, errno, path, err);
    }
    if (fstat(fd, &st) != 0) {
        return failed(fd, errno, path, err);
    }
    if (!S_ISREG(st.st_mode)) {
        return refuse(fd, st.st_mode, path, err);
    }
    flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
        return failed(fd, errno, path, err);
    }
    fp = fdopen(fd, "rb");
    if (fp == NULL) {
        return failed(fd, errno, path, err);
    }
    return fp;
}
