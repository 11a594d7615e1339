/*
 * out_file.h - how every output file of the `pedalsim` commands is written
 * (the `sim --log` CSV, the tables of `optimize`, the C source of
 * `table2c`), and the end-of-command check of standard output
 * (targets/linux).
 *
 * The path rule (ps_out_open, ps_out_check)
 *   - "-" is standard output; it and one of the process's own open
 *     descriptors, named /dev/stdout,
 *     /dev/stderr, /dev/fd/N, /proc/self/fd/N or a link leading to one, is
 *     written through a copy of the descriptor (F_DUPFD_CLOEXEC), whatever
 *     it is open on: a file the shell opened (`>> f` keeps appending to f,
 *     `> f` writes where the redirection points; neither is replaced), a
 *     pipe, a socket, a terminal. Refused: a descriptor not open for
 *     writing (/dev/stdin from a file) or open on a folder;
 *   - a symbolic link is followed (relative targets against the link's
 *     folder, at most 40 links) and the rule applies to the file it names;
 *     the link itself is kept; a link to a pipe, socket or device is opened
 *     through the link (another process's /proc/PID/fd/N on a pipe: its
 *     text, "pipe:[N]", is no path);
 *   - a regular file, or a name that does not exist yet: the output is
 *     written to a new temporary file in the same folder,
 *     <target>.tmp.XXXXXX (unique, mkstemp: it never clobbers a file of the
 *     user's; the target's last component cut before the suffix when the
 *     name would exceed NAME_MAX or the path PATH_MAX - 1 bytes, so a name
 *     of 255 bytes or a path of 4095 can be written, unless the folder's
 *     path leaves no room for the suffix), and renamed onto the target by
 *     ps_out_commit. A failed or
 *     interrupted write leaves the old file (or no file) in place and
 *     removes the temporary one. A replaced file keeps its permission
 *     bits; a new one gets 0666 minus the umask. A command that does not
 *     catch SIGINT, SIGTERM or SIGHUP itself (their action is the default
 *     when the file is opened) still dies of them, but the temporary file
 *     goes first (a handler, installed from ps_out_open to the commit or
 *     abort, removes it and re-raises the signal); one that catches them
 *     aborts the file itself;
 *   - anything else that can be opened for writing (a character device
 *     such as /dev/null, a FIFO, a terminal; a block device): written to
 *     directly, without a temporary file or a rename, so the node stays
 *     what it was; write errors are still reported (a device that is full
 *     gives "write error: No space left on device"). A socket cannot be
 *     opened and is refused;
 *   - refused before anything is written: an empty path, a folder, a
 *     folder that does not exist or is not writable, a link loop, and an
 *     existing file the final rename could not replace: one of another
 *     user in a sticky folder (S_ISVTX, like /tmp) not owned by the
 *     effective user either, unless the process has CAP_FOWNER (the
 *     kernel's rule for rename in a sticky folder);
 *   - an output that is also one of the command's inputs is the caller's
 *     to refuse, with ps_out_same_file, before opening either.
 *
 * Memory: ps_out holds two heap copies of the path until commit/abort.
 * Time: a few system calls; nothing is read back.
 */
#ifndef PS_OUT_FILE_H
#define PS_OUT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    FILE *f;    /* the stream to write to                                  */
    char *path; /* the file written (links followed)                       */
    char *tmp;  /* the temporary file, NULL when writing directly          */
} ps_out;

/* Opens path for writing (rule above). 0, or -1 with msg = "path: what"
 * (nothing created). */
int ps_out_open(ps_out *o, const char *path, char *msg, size_t msg_size);

/* Flushes the stream, syncs the temporary file to the disk (fsync) and
 * closes it, then renames it onto the target (a crash leaves the old file
 * or the whole new one). 0, or -1 with msg = "path: write error: ..." or "path: cannot
 * rename ...": the target is then untouched and the temporary file gone. */
int ps_out_commit(ps_out *o, char *msg, size_t msg_size);

/* Closes the stream and removes the temporary file (after an error). */
void ps_out_abort(ps_out *o);

/* Removes every temporary file not yet committed or aborted, and nothing
 * else: for a signal handler that is about to end the process (it is
 * async-signal-safe: unlink only; errno is kept). */
void ps_out_remove_pending(void);

/* Whether path could be written by ps_out_open, checked before a long
 * computation: the same refusals as ps_out_open, and for a new or regular
 * file a temporary file is created in its folder and removed again. A
 * device or FIFO is only checked for write permission (opening a FIFO
 * would wait for a reader). 0, or -1 with msg. */
int ps_out_check(const char *path, char *msg, size_t msg_size);

/* The descriptor N when path names one of the process's own open
 * descriptors ("-" for 1, /dev/stdout, /dev/fd/N, /proc/self/fd/N or a
 * link leading to one: the first rule above), else -1. A few system calls. */
int ps_out_own_fd(const char *path);

/* For an output opened by other means than ps_out_open (truncated in
 * place, or by fopen): a copy of the process's own descriptor path names
 * (F_DUPFD_CLOEXEC; the first rule above, with its refusals). The new
 * descriptor; -1 when path names none of them; -2 with msg ("path: what")
 * when it does but cannot be written. A few system calls. */
int ps_out_dup_own(const char *path, char *msg, size_t msg_size);

/* Whether path ("-" or a name) is the file standard output is (links
 * followed: /dev/stdout, or the file or pipe the shell redirected it to),
 * never when standard output is a character device (a terminal or
 * /dev/null may well take two outputs). 1 or 0. A few system calls. */
int ps_out_is_stdout(const char *path);

/* Whether writing out_path (links followed, as ps_out_open would) would
 * write the existing file in_path names (same device and inode; in_path's
 * links followed too). 1 or 0; 0 also when either does not exist or
 * cannot be examined (the open of the input or output then reports it).
 * A few system calls. */
int ps_out_same_file(const char *out_path, const char *in_path);

/* Whether two output paths would write the same file (links followed, as
 * ps_out_open would): the same device and inode when both exist, the same
 * folder (device and inode) and name when neither does. 1 or 0; 0 also
 * when one exists and the other not, or either cannot be examined. A few
 * system calls. */
int ps_out_same_output(const char *a_path, const char *b_path);

/* The end of a command: flushes standard output and checks it for errors
 * (a full disk, a closed pipe). Returns rc when all went well; otherwise
 * prints "pedalsim CMD: standard output: write error: ..." on stderr and
 * returns 1 (or rc if that is already a failure). */
int ps_out_stdout_status(int rc, const char *cmd);

#endif /* PS_OUT_FILE_H */
