/*
 * tests/support/runprog.h - running one of the programs from a test: the
 * tests that check a program's exit codes, messages and files run the real
 * binary. Include after <cmocka.h>; needs _XOPEN_SOURCE 700 (or POSIX
 * 2008) before the system headers.
 */
#ifndef IMOABC_TEST_RUNPROG_H
#define IMOABC_TEST_RUNPROG_H

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* Run args[0] with args (NULL-terminated): stdout to out_path and stderr to
 * err_path (each /dev/null when NULL), its files limited to max_file_bytes
 * when that is not 0 (a full disk, in effect: a write past it fails). The
 * program must exit (not die of a signal); returns its exit code. */
static inline int run_program(const char *const *args, const char *out_path,
                              const char *err_path, long max_file_bytes)
{
    pid_t pid = fork();
    int status = 0;

    if (pid == 0) {
        int nul = open("/dev/null", O_WRONLY);
        int ofd = out_path != NULL ? open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644) : nul;
        int efd = err_path != NULL ? open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644) : nul;
        if (nul >= 0 && ofd >= 0 && efd >= 0) {
            dup2(ofd, 1);
            dup2(efd, 2);
        }
        if (max_file_bytes > 0) {
            struct rlimit lim;
            lim.rlim_cur = lim.rlim_max = (rlim_t)max_file_bytes;
            signal(SIGXFSZ, SIG_IGN); /* a failed write, not a killed process */
            if (setrlimit(RLIMIT_FSIZE, &lim) != 0) {
                _exit(126);
            }
        }
        execv(args[0], (char *const *)args);
        _exit(127);
    }
    assert_true(pid > 0);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    return WEXITSTATUS(status);
}

#endif /* IMOABC_TEST_RUNPROG_H */
