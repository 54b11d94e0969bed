/*
 * tests/support/textfile.h - whole small text files for the tests that run
 * the programs: write one, read one back. Include after <cmocka.h>.
 */
#ifndef IMOABC_TEST_TEXTFILE_H
#define IMOABC_TEST_TEXTFILE_H

#include <stdio.h>

/* Write text to path, replacing it. */
static inline void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_true(fputs(text, f) >= 0);
    assert_int_equal(fclose(f), 0);
}

/* The whole of a small file, NUL-terminated, cut to len - 1 bytes. */
static inline void read_text(const char *path, char *buf, size_t len)
{
    FILE *f = fopen(path, "r");
    size_t n;
    assert_non_null(f);
    n = fread(buf, 1, len - 1, f);
    buf[n] = '\0';
    assert_int_equal(fclose(f), 0);
}

#endif /* IMOABC_TEST_TEXTFILE_H */
