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

#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

/* What a file of this mode is when it is not a regular file, for a
 * message ("a FIFO (named pipe)", "a directory", ...); NULL when it is. */
const char *imoabc_file_kind(mode_t mode);

/* Open path for binary reading. Returns the stream, or NULL with the cause
 * in why (always NUL-terminated when why_len > 0): the system's words when
 * it cannot be opened ("No such file or directory"), or "a FIFO (named
 * pipe), not a regular file" and the like. The open does not block (a
 * FIFO), and the type is that of the descriptor opened, not of the name a
 * moment before. */
FILE *imoabc_file_open_regular(const char *path, char *why, size_t why_len);

#endif /* IMOABC_MAPIO_FILE_H */
