/*
 * mapio_internal.h - what the map readers share: a bounded line reader,
 * tokens, strict number parsing, and opening only regular files (file.h).
 * Errors are filled with imoabc_error_fail (imoabc/error.h). Not installed.
 */
#ifndef IMOABC_MAPIO_INTERNAL_H
#define IMOABC_MAPIO_INTERNAL_H

#include <stdint.h>
#include <stdio.h>

#include "imoabc/error.h"
#include "imoabc/mapio.h"
#include "mapio/file.h"

/* Longest line any text map may have, newline excluded. A longer line is a
 * PARSE error, never cut. */
#define IMOABC_MAPIO_LINE_MAX 4096

/* Most lines a text map may have: bounds every read loop. */
#define IMOABC_MAPIO_MAX_LINES (1L << 24)

/* Most tokens one native line may carry: a polygon at full capacity plus
 * its keyword; counting goes on past it so that overflow is detected. */
#define IMOABC_MAPIO_MAX_TOKENS (2 * IMOABC_MAX_POLY_VERTICES + 8)

/* Longest file path the readers build (the ROS image next to its YAML). */
#define IMOABC_MAPIO_PATH_MAX 4096

/* The file name an error about path shows: "(null)" for a NULL path, as the
 * readers have always said (imoabc_error_fail takes NULL as "no file"). */
#define IMOABC_MAPIO_SHOWN(path) ((path) != NULL ? (path) : "(null)")

typedef struct {
    FILE *fp;
    const char *path;
    int32_t line;                         /* 1-based number of the last line read */
    int32_t len;                          /* characters in buf, CR/LF stripped */
    char buf[IMOABC_MAPIO_LINE_MAX + 2];  /* NUL-terminated */
} imoabc_mapio_reader_t;

typedef struct {
    int32_t count;                        /* tokens on the line, may exceed stored */
    int32_t stored;                       /* tokens kept in tok[] */
    char *tok[IMOABC_MAPIO_MAX_TOKENS];   /* point into the reader's buffer */
} imoabc_mapio_tokens_t;

/* Open path for binary reading into r. IO error when it cannot be opened. */
imoabc_status_t imoabc_mapio_open(imoabc_mapio_reader_t *r, const char *path,
                                  imoabc_map_error_t *err);
void imoabc_mapio_close(imoabc_mapio_reader_t *r);

/* Read the next line into r->buf. Returns 1 for a line, 0 at end of file,
 * or a negative status: PARSE (line too long, NUL byte), IO (read error),
 * CAPACITY (more than IMOABC_MAPIO_MAX_LINES lines). */
int imoabc_mapio_read_line(imoabc_mapio_reader_t *r, imoabc_map_error_t *err);

/* Split s in place at spaces and tabs; a '#' starts a comment that runs to
 * the end of the line. */
void imoabc_mapio_tokenize(char *s, imoabc_mapio_tokens_t *t);

/* Parse a decimal number that must fill the whole token and be finite.
 * Returns 0 and writes *out, or -1 with a reason in why (>= 64 bytes). */
int imoabc_mapio_parse_double(const char *s, double *out, char *why, size_t why_len);

/* Parse a non-negative decimal integer (digits only) no larger than max.
 * Returns 0 and writes *out, or -1. */
int imoabc_mapio_parse_uint(const char *s, int64_t max, int64_t *out);

/* Case-insensitive test that path ends with suffix (".yaml"). */
int imoabc_mapio_has_suffix(const char *path, const char *suffix);

/* Copy the file name of path without directory and extension into out. A
 * stem longer than out_len - 1 is shortened: it is only a label. */
void imoabc_mapio_stem(const char *path, char *out, size_t out_len);

/* Check dims against the compile-time caps: CAPACITY with a reason when
 * they exceed them, INVAL when below 1. */
imoabc_status_t imoabc_mapio_check_dims(int64_t width, int64_t height, const char *path,
                                        int32_t line, imoabc_map_error_t *err);

/* Check that grid has the dimensions a file gave (INVAL otherwise). */
imoabc_status_t imoabc_mapio_check_grid(const imoabc_grid_t *grid, int32_t width,
                                        int32_t height, const char *path,
                                        imoabc_map_error_t *err);

/* The three readers. probe fills info's header fields (the caller's options
 * untouched); load fills an initialised, cleared grid without finalizing. */
imoabc_status_t imoabc_mapio_native_probe(const char *path, imoabc_map_info_t *info,
                                          imoabc_map_error_t *err);
imoabc_status_t imoabc_mapio_native_load(const char *path, const imoabc_map_info_t *info,
                                         imoabc_grid_t *grid, imoabc_map_error_t *err);
imoabc_status_t imoabc_mapio_ros_probe(const char *path, imoabc_map_info_t *info,
                                       imoabc_map_error_t *err);
imoabc_status_t imoabc_mapio_ros_load(const char *path, const imoabc_map_info_t *info,
                                      imoabc_grid_t *grid, imoabc_map_error_t *err);
/* The image a ROS YAML names, resolved as ros_load resolves it. */
imoabc_status_t imoabc_mapio_ros_image(const char *path, char *out, size_t out_len,
                                       imoabc_map_error_t *err);
imoabc_status_t imoabc_mapio_movingai_probe(const char *path, imoabc_map_info_t *info,
                                            imoabc_map_error_t *err);
imoabc_status_t imoabc_mapio_movingai_load(const char *path, const imoabc_map_info_t *info,
                                           imoabc_grid_t *grid, imoabc_map_error_t *err);

/* Why the polygon v[0..n) is not a simple convex polygon, or NULL; vertex
 * receives the 1-based vertex at fault (0 when global), kept the vertices
 * left after those on straight edges (native_poly.c). */
const char *imoabc_mapio_polygon_problem(const imoabc_point_t *v, int32_t n, int32_t *vertex,
                                         imoabc_point_t *kept, int32_t *n_kept);

/* Area of the convex polygon v[0..n) clipped to [x0, x1] x [y0, y1]. */
double imoabc_mapio_clipped_area(const imoabc_point_t *v, int32_t n, double x0, double y0,
                                 double x1, double y1);

#endif /* IMOABC_MAPIO_INTERNAL_H */
