/*
 * apps/outputs.c - a program's output files, all or none (see outputs.h).
 *
 * Every name is checked before anything is written, each output is written
 * under a temporary name beside the file it replaces, and only when all of
 * them are written are they renamed into place. A rename replaces what the
 * name is, so it is only ever done onto a regular file (or where there is
 * nothing yet): a directory, a FIFO, a device or a socket is refused, and a
 * symbolic link is written through (its target is replaced, the link stays).
 * While temporaries exist, SIGINT, SIGTERM and SIGHUP remove them before the
 * program ends as the signal says: an interrupted run leaves nothing.
 */
/* realpath, S_ISVTX: XSI */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mapio/file.h"
#include "outputs.h"

/* The kernel's rule for links in shared folders (fs.protected_symlinks),
 * which a path resolved by hand would step around: in a sticky folder that
 * anyone may write (/tmp), a link is only followed when it belongs to us or
 * to the folder's owner. */
static int link_may_be_followed(const char *path, const struct stat *link)
{
    const char *slash = strrchr(path, '/');
    char dir[IMOABC_OUT_NAME_MAX];
    struct stat d;
    int len = slash == NULL ? 1 : slash == path ? 1 : (int)(slash - path);

    if (len >= (int)sizeof dir) {
        return 0;
    }
    (void)snprintf(dir, sizeof dir, "%.*s", len, slash == NULL ? "." : path);
    if (stat(dir, &d) != 0) {
        return 0;
    }
    if ((d.st_mode & S_ISVTX) == 0 || (d.st_mode & S_IWOTH) == 0) {
        return 1;
    }
    return link->st_uid == geteuid() || link->st_uid == d.st_uid;
}

/* Fills f->target and f->mode (-1: no file yet), or says why not. */
static int check_one(imoabc_out_file_t *f, char *why, size_t n)
{
    struct stat st;
    const char *kind;

    if (strlen(f->path) + 32 >= sizeof f->target) {
        (void)snprintf(why, n, "cannot write %s: name too long", f->path);
        return -1;
    }
    f->mode = -1;
    strcpy(f->target, f->path);
    if (lstat(f->path, &st) != 0) {
        if (errno == ENOENT) {
            return 0; /* a new file: its folder is tried when the temporary is made */
        }
        (void)snprintf(why, n, "cannot write %s: %s", f->path, strerror(errno));
        return -1;
    }
    if (S_ISLNK(st.st_mode)) {
        char *real;
        if (!link_may_be_followed(f->path, &st)) {
            (void)snprintf(why, n,
                           "cannot write %s: it is a symbolic link of another user in a shared "
                           "folder; not followed",
                           f->path);
            return -1;
        }
        real = realpath(f->path, NULL);
        if (real == NULL || strlen(real) + 32 >= sizeof f->target || stat(real, &st) != 0) {
            (void)snprintf(why, n, "cannot write %s: it is a symbolic link %s", f->path,
                           real == NULL && errno == ENOENT ? "to a missing file"
                                                           : "that cannot be followed");
            free(real);
            return -1;
        }
        strcpy(f->target, real);
        free(real);
    }
    kind = imoabc_file_kind(st.st_mode);
    if (kind != NULL) {
        if (strcmp(f->target, f->path) == 0) {
            (void)snprintf(why, n, "cannot write %s: it is %s; outputs go to regular files only",
                           f->path, kind);
        } else {
            (void)snprintf(why, n,
                           "cannot write %s: it is a symbolic link to %s, which is %s; outputs "
                           "go to regular files only",
                           f->path, f->target, kind);
        }
        return -1;
    }
    if (access(f->target, W_OK) != 0) {
        (void)snprintf(why, n, "cannot write %s: %s", f->path, strerror(errno));
        return -1;
    }
    f->mode = (long)(st.st_mode & 0777);
    return 0;
}

/* Make f->tmp, empty, beside f->target, with the mode of the file it will
 * replace. O_EXCL: never a file (or link) that was there. */
static int reserve_one(imoabc_out_file_t *f, char *why, size_t n)
{
    int fd;

    (void)snprintf(f->tmp, sizeof f->tmp, "%s.%ld.part", f->target, (long)getpid());
    fd = open(f->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        (void)snprintf(why, n, "cannot write %s: %s", f->path, strerror(errno));
        return -1;
    }
    f->reserved = 1;
    if (f->mode >= 0 && fchmod(fd, (mode_t)f->mode) != 0) {
        (void)snprintf(why, n, "cannot write %s: %s", f->path, strerror(errno));
        (void)close(fd);
        return -1;
    }
    if (close(fd) != 0) {
        (void)snprintf(why, n, "cannot write %s: %s", f->path, strerror(errno));
        return -1;
    }
    return 0;
}

/* The set whose temporaries exist, for the signal handler; one at a time. */
static imoabc_out_set_t *volatile pending;
static const int guarded[3] = {SIGINT, SIGTERM, SIGHUP};
static struct sigaction before[3];
static int installed[3];

/* Remove the temporaries (unlink is async-signal-safe), then end as the
 * signal would have ended the program. */
static void on_signal(int sig)
{
    imoabc_out_set_t *s = pending;
    struct sigaction dfl;
    int k;

    if (s != NULL) {
        for (k = 0; k < s->count; ++k) {
            if (s->file[k].reserved) {
                (void)unlink(s->file[k].tmp);
            }
        }
    }
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    (void)sigemptyset(&dfl.sa_mask);
    (void)sigaction(sig, &dfl, NULL);
    (void)raise(sig);
}

static void guard(imoabc_out_set_t *s)
{
    struct sigaction sa;
    int i;

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
    pending = s;
    for (i = 0; i < 3; ++i) {
        /* A signal the caller ignores (nohup) stays ignored. */
        installed[i] = sigaction(guarded[i], NULL, &before[i]) == 0 &&
                       before[i].sa_handler != SIG_IGN &&
                       sigaction(guarded[i], &sa, NULL) == 0;
    }
}

static void unguard(void)
{
    int i;

    for (i = 0; i < 3; ++i) {
        if (installed[i]) {
            (void)sigaction(guarded[i], &before[i], NULL);
            installed[i] = 0;
        }
    }
    pending = NULL;
}

int imoabc_out_begin(imoabc_out_set_t *s, const char *const *paths, int n)
{
    int k;

    memset(s, 0, sizeof *s);
    if (n < 0 || n > IMOABC_OUT_MAX) {
        (void)snprintf(s->why, sizeof s->why, "at most %d outputs", IMOABC_OUT_MAX);
        return -1;
    }
    s->count = n;
    for (k = 0; k < n; ++k) {
        s->file[k].path = paths[k];
        if (paths[k] != NULL && check_one(&s->file[k], s->why, sizeof s->why) != 0) {
            return -1;
        }
    }
    guard(s);
    for (k = 0; k < n; ++k) {
        if (paths[k] != NULL && reserve_one(&s->file[k], s->why, sizeof s->why) != 0) {
            imoabc_out_abort(s);
            return -1;
        }
    }
    return 0;
}

int imoabc_out_check(const char *const *paths, int n, char *why, size_t why_len)
{
    static imoabc_out_set_t probe; /* large: not on the stack */

    if (imoabc_out_begin(&probe, paths, n) != 0) {
        (void)snprintf(why, why_len, "%s", probe.why);
        return -1;
    }
    imoabc_out_abort(&probe);
    return 0;
}

const char *imoabc_out_tmp(const imoabc_out_set_t *s, int k)
{
    return k >= 0 && k < s->count && s->file[k].reserved ? s->file[k].tmp : NULL;
}

int imoabc_out_commit(imoabc_out_set_t *s)
{
    int k, done = 0, total = 0;

    for (k = 0; k < s->count; ++k) {
        total += s->file[k].reserved;
    }
    for (k = 0; k < s->count; ++k) {
        imoabc_out_file_t *f = &s->file[k];
        if (!f->reserved) {
            continue;
        }
        if (rename(f->tmp, f->target) != 0) {
            (void)snprintf(s->why, sizeof s->why, "cannot write %s: %s (%d of %d outputs kept)",
                           f->path, strerror(errno), done, total);
            imoabc_out_abort(s);
            return -1;
        }
        f->reserved = 0;
        ++done;
    }
    unguard();
    return 0;
}

void imoabc_out_abort(imoabc_out_set_t *s)
{
    int k;

    for (k = 0; k < s->count; ++k) {
        if (s->file[k].reserved) {
            (void)remove(s->file[k].tmp);
            s->file[k].reserved = 0;
        }
    }
    unguard();
}
