/*
 * apps/outputs.h - a program's output files: telling whether an output
 * would overwrite an input (two names may be one file: a link, "./x" and
 * "x", a path through another folder; static inline, uses stat(2)), and
 * writing all of them or none (outputs.c).
 */
#ifndef IMOABC_APPS_OUTPUTS_H
#define IMOABC_APPS_OUTPUTS_H

#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "imoabc/mapio.h"

/* Where a file is: the device and inode of the file when it exists, else
 * those of its directory and its last name (an output not yet written). */
typedef struct {
    dev_t dev;
    ino_t ino;
    const char *base; /* NULL when the file exists */
} imoabc_cli_file_id_t;

/* Returns 0 when neither the file nor its directory can be found. */
static inline int imoabc_cli_file_id(const char *path, imoabc_cli_file_id_t *id)
{
    struct stat st;
    char dir[1024];
    const char *slash = strrchr(path, '/');
    size_t n;

    if (stat(path, &st) == 0) {
        id->dev = st.st_dev;
        id->ino = st.st_ino;
        id->base = NULL;
        return 1;
    }
    n = slash == NULL ? 0 : (size_t)(slash - path);
    if (n >= sizeof dir) {
        return 0;
    }
    if (slash == NULL) {
        strcpy(dir, ".");
    } else {
        memcpy(dir, path, n);
        dir[n] = '\0';
        if (n == 0) {
            strcpy(dir, "/");
        }
    }
    if (stat(dir, &st) != 0) {
        return 0;
    }
    id->dev = st.st_dev;
    id->ino = st.st_ino;
    id->base = slash == NULL ? path : slash + 1;
    return 1;
}

/* 1 when a and b name one file: the same name, the same existing file (as
 * through a link or another path), or the same name in the same directory. */
static inline int imoabc_cli_same_file(const char *a, const char *b)
{
    imoabc_cli_file_id_t ia, ib;

    if (strcmp(a, b) == 0) {
        return 1;
    }
    if (!imoabc_cli_file_id(a, &ia) || !imoabc_cli_file_id(b, &ib) || ia.dev != ib.dev ||
        ia.ino != ib.ino) {
        return 0;
    }
    if (ia.base == NULL || ib.base == NULL) {
        return ia.base == ib.base;
    }
    return strcmp(ia.base, ib.base) == 0;
}

/* The inputs a map file stands for: the file itself and, for a ROS map,
 * the image its YAML names (left "" when the YAML cannot be read: the
 * load reports that). */
typedef struct {
    const char *map;
    char image[4096];
} imoabc_cli_map_files_t;

static inline void imoabc_cli_map_files(const char *map, imoabc_cli_map_files_t *f)
{
    f->map = map;
    f->image[0] = '\0';
    if (map != NULL) {
        (void)imoabc_map_image_path(map, f->image, (int32_t)sizeof f->image, NULL);
    }
}

/* 1 when out names the map or its image. */
static inline int imoabc_cli_overwrites_map(const char *out, const imoabc_cli_map_files_t *f)
{
    return f->map != NULL &&
           (imoabc_cli_same_file(out, f->map) ||
            (f->image[0] != '\0' && imoabc_cli_same_file(out, f->image)));
}

/* ---- all or none (outputs.c) ----
 *
 *   imoabc_out_begin   checks every name (absent, or a regular file this
 *                      user may write, or a symbolic link to one), then
 *                      makes an empty temporary beside each file;
 *   write each output into imoabc_out_tmp(set, k);
 *   imoabc_out_commit  renames them all into place;
 *   imoabc_out_abort   (on a failed write) removes the temporaries.
 * While temporaries exist, SIGINT, SIGTERM and SIGHUP remove them first.
 *
 * A directory, FIFO, device or socket is refused before anything is
 * written: a rename would replace it by a regular file. A symbolic link is
 * written through: the file it names gets the content and the link stays,
 * as with the shell's '>' (a link to a missing file is refused). */
#define IMOABC_OUT_MAX 8
#define IMOABC_OUT_NAME_MAX 4200 /* PATH_MAX and the temporary's suffix */

typedef struct {
    const char *path;                 /* as given; NULL: no such output */
    char target[IMOABC_OUT_NAME_MAX]; /* the file replaced: path or its link's target */
    char tmp[IMOABC_OUT_NAME_MAX];    /* written first, renamed onto target */
    long mode;                        /* permissions of the file replaced, -1: none */
    int reserved;                     /* tmp exists and is ours */
} imoabc_out_file_t;

typedef struct {
    imoabc_out_file_t file[IMOABC_OUT_MAX];
    int count;
    char why[2 * IMOABC_OUT_NAME_MAX + 256]; /* "cannot write FILE: reason" after a failure */
} imoabc_out_set_t;

/* paths[k] may be NULL (that output was not asked for). 0, or -1 with
 * s->why, nothing written and no temporary left. */
int imoabc_out_begin(imoabc_out_set_t *s, const char *const *paths, int n);
/* Where to write output k (NULL when it was not asked for). */
const char *imoabc_out_tmp(const imoabc_out_set_t *s, int k);
/* 0, or -1 with s->why (which says how many were already in place). */
int imoabc_out_commit(imoabc_out_set_t *s);
void imoabc_out_abort(imoabc_out_set_t *s);

/* Before the work that makes the outputs: would imoabc_out_begin succeed
 * for paths? Tries it (every check, every temporary made) and undoes it.
 * 0, or -1 with the reason in why. Nothing is left behind either way. */
int imoabc_out_check(const char *const *paths, int n, char *why, size_t why_len);

#endif /* IMOABC_APPS_OUTPUTS_H */
