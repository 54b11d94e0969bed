/*
 * mapio/file.h - opening an input file only when it is a regular file.
 *
 * Every reader of files (maps, ROS images, scenarios, the render CSVs, LCM
 * logs) opens through here: a FIFO would block the reader until some
 * writer came, a directory reads as an empty or broken file, a device as
 * anything. Not for the core (it does no I/O).
 */
#ifndef IMOABC_MAPIO_FILE_H
#define IMOABC_MAPIO_FILE_H

#include <stdio.h>
#include <sys/types.h>

#include "imoabc/error.h"

/* What a file of this mode is when it is not a regular file, for a
 * message ("a FIFO (named pipe)", "a directory", ...); NULL when it is. */
const char *imoabc_file_kind(mode_t mode);

/* Open path for binary reading. Returns the stream (err left alone), or
 * NULL with err (may be NULL) about path, line 0, and the bare cause as its
 * reason: the system's words when it cannot be opened ("No such file or
 * directory"), or "a FIFO (named pipe), not a regular file" and the like.
 * Callers put that cause into their own words ("cannot open: ...") with
 * imoabc_error_fail; the reason is short (under 96 bytes). The open does
 * not block (a FIFO), and the type is that of the descriptor opened, not of
 * the name a moment before. */
FILE *imoabc_file_open_regular(const char *path, imoabc_error_t *err);

#endif /* IMOABC_MAPIO_FILE_H */
