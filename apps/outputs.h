/*
 * apps/outputs.h - telling whether an output file would overwrite an input:
 * two names may be one file (a link, "./x" and "x", a path through another
 * folder). Header-only (static inline) like cli.h; uses stat(2).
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

#endif /* IMOABC_APPS_OUTPUTS_H */
