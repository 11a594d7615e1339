/*
 * out_file.c - output files of the `pedalsim` commands (rule in
 * out_file.h).
 */
#include "out_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_LINKS 40

static char *dup_str(const char *s)
{
    const size_t n = strlen(s) + 1u;
    char *d = (char *)malloc(n);
    if (d != NULL) {
        memcpy(d, s, n);
    }
    return d;
}

/* Whether dir (a real path) is this process's descriptor folder:
 * /proc/<pid>/fd or /proc/<pid>/task/<tid>/fd. */
static int is_own_fd_dir(const char *dir)
{
    char own[64];
    const int n = snprintf(own, sizeof own, "/proc/%ld/", (long)getpid());
    const char *rest;
    if (n <= 0 || (size_t)n >= sizeof own || strncmp(dir, own, (size_t)n) != 0) {
        return 0;
    }
    rest = dir + n;
    if (strncmp(rest, "task/", 5) == 0) {
        const char *c = rest + 5;
        if (*c < '0' || *c > '9') {
            return 0;
        }
        while (*c >= '0' && *c <= '9') {
            c++;
        }
        rest = c[0] == '/' ? c + 1 : "";
    }
    return strcmp(rest, "fd") == 0;
}

/* N when the link p is this process's own open descriptor N
 * (/proc/<pid>/fd/N; /proc/self/fd/N, /dev/fd/N and /dev/stdout lead
 * there), else -1. */
static int own_fd_link(const char *p)
{
    const char *slash = strrchr(p, '/');
    const char *name = slash != NULL ? slash + 1 : p;
    const char *c;
    char *dir, *real;
    long n = 0;
    int own;
    if (*name == '\0') {
        return -1;
    }
    for (c = name; *c != '\0'; c++) {
        if (*c < '0' || *c > '9' || n > (INT_MAX - 9) / 10) {
            return -1;
        }
        n = n * 10 + (*c - '0');
    }
    if (slash == NULL) {
        dir = dup_str(".");
    } else if (slash == p) {
        dir = dup_str("/");
    } else {
        dir = dup_str(p);
        if (dir != NULL) {
            dir[slash - p] = '\0';
        }
    }
    if (dir == NULL) {
        return -1;
    }
    real = realpath(dir, NULL);
    own = real != NULL && is_own_fd_dir(real);
    free(real);
    free(dir);
    return own && fcntl((int)n, F_GETFL) != -1 ? (int)n : -1;
}

/* The file path names once its symbolic links are followed: *res (heap),
 * *exists and its lstat in *st. When a link on the way is one of the
 * process's own descriptors (/dev/stdout, /dev/fd/N, /proc/self/fd/N),
 * *res is that link, *fd_of its descriptor and *st the descriptor's fstat;
 * otherwise *fd_of is -1. 0, or -1 with msg. */
static int resolve(const char *path, char **res, int *exists, struct stat *st, int *fd_of,
                   char *msg, size_t msg_size)
{
    char *p;
    int links;
    *fd_of = -1;
    if (path[0] == '\0') {
        snprintf(msg, msg_size, "empty output path");
        return -1;
    }
    if (strcmp(path, "-") == 0) {
        *res = dup_str("standard output");
        if (*res == NULL || fstat(STDOUT_FILENO, st) != 0) {
            snprintf(msg, msg_size, "standard output: %s",
                     *res == NULL ? "out of memory" : strerror(errno));
            free(*res);
            *res = NULL;
            return -1;
        }
        *exists = 1;
        *fd_of = STDOUT_FILENO;
        return 0;
    }
    p = dup_str(path);
    for (links = 0; p != NULL; links++) {
        char *target, *next, *slash;
        ssize_t len;
        size_t cap;
        if (lstat(p, st) != 0) {
            if (errno == ENOENT) {
                *exists = 0;
                *res = p;
                return 0;
            }
            snprintf(msg, msg_size, "%s: %s", p, strerror(errno));
            free(p);
            return -1;
        }
        if (!S_ISLNK(st->st_mode)) {
            *exists = 1;
            *res = p;
            return 0;
        }
        {
            /* One of our own descriptors is written through a copy of it: it
             * names an open file (the text of a pipe's, "pipe:[N]", is no
             * path at all), and a file the shell opened, perhaps to append,
             * must be written where the descriptor points, not replaced. */
            struct stat to;
            const int fd = own_fd_link(p);
            if (fd >= 0 && fstat(fd, &to) == 0) {
                *st = to;
                *exists = 1;
                *res = p;
                *fd_of = fd;
                return 0;
            }
        }
        if (links == MAX_LINKS) {
            snprintf(msg, msg_size, "%s: more than %d symbolic links (a loop?)", path, MAX_LINKS);
            free(p);
            return -1;
        }
        /* /proc's links report a size of 64 whatever their text's length */
        cap = st->st_size > (off_t)PATH_MAX ? (size_t)st->st_size : (size_t)PATH_MAX;
        target = (char *)malloc(cap + 2u);
        if (target == NULL) {
            break;
        }
        len = readlink(p, target, cap + 1u);
        if (len < 0 || (size_t)len > cap) {
            snprintf(msg, msg_size, "%s: cannot read the symbolic link: %s", p,
                     len < 0 ? strerror(errno) : "it changed while being read");
            free(target);
            free(p);
            return -1;
        }
        target[len] = '\0';
        slash = strrchr(p, '/');
        if (target[0] == '/' || slash == NULL) {
            next = target; /* absolute, or relative to the current folder (= the link's) */
        } else {
            const size_t dir_len = (size_t)(slash - p) + 1u;
            next = (char *)malloc(dir_len + (size_t)len + 1u);
            if (next != NULL) {
                memcpy(next, p, dir_len);
                memcpy(next + dir_len, target, (size_t)len + 1u);
            }
            free(target);
        }
        {
            /* A link whose text names nothing (another process's descriptor
             * on a pipe or socket: "pipe:[N]") to a pipe, socket or device is
             * opened through the link. */
            struct stat to, nx;
            if (next != NULL && lstat(next, &nx) != 0 && stat(p, &to) == 0 &&
                !S_ISREG(to.st_mode) && !S_ISDIR(to.st_mode)) {
                free(next);
                *st = to;
                *exists = 1;
                *res = p;
                return 0;
            }
        }
        free(p);
        p = next;
    }
    snprintf(msg, msg_size, "%s: out of memory", path);
    free(p);
    return -1;
}

/* Refusals common to open and check: a folder, a socket. */
static int refuse_kind(const char *path, const struct stat *st, char *msg, size_t msg_size)
{
    if (S_ISDIR(st->st_mode)) {
        snprintf(msg, msg_size, "%s: is a folder, not a file", path);
        return -1;
    }
    if (S_ISSOCK(st->st_mode)) {
        snprintf(msg, msg_size, "%s: is a socket, cannot be written as a file", path);
        return -1;
    }
    return 0;
}

/* Whether the process has CAP_FOWNER in its effective set (bit 3 of
 * CapEff in /proc/self/status); without /proc, whether it runs as root. */
static int have_cap_fowner(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    int known = 0, have = 0;
    if (f != NULL) {
        char line[256];
        while (fgets(line, sizeof line, f) != NULL) {
            if (strncmp(line, "CapEff:", 7) == 0) {
                char *end;
                const unsigned long long caps = strtoull(line + 7, &end, 16);
                if (end != line + 7) {
                    known = 1;
                    have = ((caps >> 3) & 1u) != 0u; /* CAP_FOWNER = 3 */
                }
                break;
            }
        }
        fclose(f);
    }
    return known ? have : geteuid() == 0;
}

/* The rename of a temporary file onto the existing target (lstat in *st)
 * is refused by the kernel when its folder is sticky (S_ISVTX, like /tmp)
 * and neither the folder nor the target belongs to the effective user,
 * unless the process has CAP_FOWNER. 0, or -1 with msg. */
static int refuse_sticky(const char *target, const struct stat *st, char *msg, size_t msg_size)
{
    struct stat dst;
    const char *slash = strrchr(target, '/');
    char *dir;
    uid_t me;
    int rc = 0;
    if (slash == NULL) {
        dir = dup_str(".");
    } else {
        const size_t n = slash == target ? 1u : (size_t)(slash - target);
        dir = (char *)malloc(n + 1u);
        if (dir != NULL) {
            memcpy(dir, target, n);
            dir[n] = '\0';
        }
    }
    if (dir == NULL) {
        snprintf(msg, msg_size, "%s: out of memory", target);
        return -1;
    }
    me = geteuid();
    if (stat(dir, &dst) == 0 && (dst.st_mode & S_ISVTX) != 0 && dst.st_uid != me &&
        st->st_uid != me && !have_cap_fowner()) {
        snprintf(msg, msg_size,
                 "%s: cannot be replaced: it belongs to another user (uid %ju) in the sticky "
                 "folder %s (only its owner, the folder's owner or root may replace it)",
                 target, (uintmax_t)st->st_uid, dir);
        rc = -1;
    }
    free(dir);
    return rc;
}

/* A new temporary file next to target: its descriptor (name in *tmp, heap)
 * or -1 with msg. The name is <target>.tmp.XXXXXX, its last component cut
 * before the suffix as far as needed to stay a valid name (NAME_MAX bytes)
 * and path (below PATH_MAX bytes), which target itself may just be. */
static int make_temp(const char *target, char **tmp, char *msg, size_t msg_size)
{
    static const char suffix[] = ".tmp.XXXXXX";
    const size_t sfx = sizeof suffix - 1u;
    const char *slash = strrchr(target, '/');
    const size_t dir_len = slash == NULL ? 0u : (size_t)(slash - target) + 1u;
    size_t keep = strlen(target) - dir_len, n; /* bytes of the last component kept */
    int fd;
    if (keep + sfx > (size_t)NAME_MAX) {
        keep = (size_t)NAME_MAX - sfx;
    }
    if (dir_len + keep + sfx > (size_t)PATH_MAX - 1u && dir_len + sfx <= (size_t)PATH_MAX - 1u) {
        keep = (size_t)PATH_MAX - 1u - sfx - dir_len; /* else mkstemp says ENAMETOOLONG */
    }
    n = dir_len + keep;
    *tmp = (char *)malloc(n + sizeof suffix);
    if (*tmp == NULL) {
        snprintf(msg, msg_size, "%s: out of memory", target);
        return -1;
    }
    memcpy(*tmp, target, n);
    memcpy(*tmp + n, suffix, sizeof suffix);
    fd = mkstemp(*tmp);
    if (fd < 0) {
        snprintf(msg, msg_size, "%s: cannot create a file in its folder: %s", target,
                 strerror(errno));
        free(*tmp);
        *tmp = NULL;
    }
    return fd;
}

/* Temporary files being written, removed by on_fatal if SIGINT, SIGTERM or
 * SIGHUP ends the process with its default action (a command without its
 * own handler: plot, table2c; sim and optimize catch them and abort). */
#define MAX_PENDING 8
static const char *volatile pending[MAX_PENDING];
static const int fatal_sig[3] = {SIGINT, SIGTERM, SIGHUP};
static int ours[3]; /* on_fatal installed for fatal_sig[k] */

void ps_out_remove_pending(void)
{
    const int saved = errno;
    int i;
    for (i = 0; i < MAX_PENDING; i++) {
        const char *t = pending[i];
        if (t != NULL) {
            (void)unlink(t);
        }
    }
    errno = saved;
}

static void on_fatal(int sig)
{
    ps_out_remove_pending();
    /* SA_RESETHAND | SA_NODEFER: the default action, now, as if not caught */
    (void)raise(sig);
}

static void block_fatal(sigset_t *old)
{
    sigset_t set;
    int k;
    sigemptyset(&set);
    for (k = 0; k < 3; k++) {
        sigaddset(&set, fatal_sig[k]);
    }
    (void)pthread_sigmask(SIG_BLOCK, &set, old);
}

static void restore_mask(const sigset_t *old)
{
    (void)pthread_sigmask(SIG_SETMASK, old, NULL);
}

/* With the fatal signals blocked: tmp is removed if one ends the process. */
static void track(const char *tmp)
{
    int i, k;
    for (i = 0; i < MAX_PENDING && pending[i] != NULL; i++) {
    }
    if (i == MAX_PENDING) {
        return; /* more than MAX_PENDING at once: not covered (none writes so many) */
    }
    pending[i] = tmp;
    for (k = 0; k < 3; k++) {
        struct sigaction cur;
        if (!ours[k] && sigaction(fatal_sig[k], NULL, &cur) == 0 &&
            !(cur.sa_flags & SA_SIGINFO) && cur.sa_handler == SIG_DFL) {
            struct sigaction sa;
            memset(&sa, 0, sizeof sa);
            sa.sa_handler = on_fatal;
            sa.sa_flags = (int)(SA_RESETHAND | SA_NODEFER);
            sigemptyset(&sa.sa_mask);
            ours[k] = sigaction(fatal_sig[k], &sa, NULL) == 0;
        }
    }
}

static void untrack(const char *tmp)
{
    sigset_t old;
    int i, k, left = 0;
    block_fatal(&old);
    for (i = 0; i < MAX_PENDING; i++) {
        if (pending[i] == tmp) {
            pending[i] = NULL;
        }
        left += pending[i] != NULL;
    }
    for (k = 0; k < 3 && left == 0; k++) {
        struct sigaction cur;
        if (ours[k] && sigaction(fatal_sig[k], NULL, &cur) == 0 && cur.sa_handler == on_fatal) {
            struct sigaction sa;
            memset(&sa, 0, sizeof sa);
            sa.sa_handler = SIG_DFL;
            sigemptyset(&sa.sa_mask);
            (void)sigaction(fatal_sig[k], &sa, NULL);
        }
        ours[k] = 0;
    }
    restore_mask(&old);
}

/* Refusals for one of the process's own descriptors: a folder, or one not
 * open for writing. */
static int refuse_fd(const char *path, int fd, const struct stat *st, char *msg,
                     size_t msg_size)
{
    const int fl = fcntl(fd, F_GETFL);
    if (S_ISDIR(st->st_mode)) {
        snprintf(msg, msg_size, "%s: is a folder, not a file", path);
        return -1;
    }
    if (fl == -1 || (fl & O_ACCMODE) == O_RDONLY) {
        snprintf(msg, msg_size, "%s: descriptor %d is not open for writing", path, fd);
        return -1;
    }
    return 0;
}

/* A copy of the process's own descriptor fd_of (it shares the offset and
 * the flags, O_APPEND too). The descriptor, or -1 with msg. */
static int copy_fd(const char *path, int fd_of, const struct stat *st, char *msg,
                   size_t msg_size)
{
    int fd;
    if (refuse_fd(path, fd_of, st, msg, msg_size) != 0) {
        return -1;
    }
    fd = fcntl(fd_of, F_DUPFD_CLOEXEC, 0);
    if (fd < 0) {
        snprintf(msg, msg_size, "%s: cannot copy descriptor %d: %s", path, fd_of,
                 strerror(errno));
    }
    return fd;
}

/* The descriptor to write o->path through (the rule in out_file.h): a new
 * temporary file (o->tmp) for a regular or new file, the node itself for a
 * device or FIFO. The descriptor, or -1 with msg. */
static int open_target(ps_out *o, int exists, const struct stat *st, char *msg,
                       size_t msg_size)
{
    int fd;
    if (exists && (refuse_kind(o->path, st, msg, msg_size) != 0 ||
                   (S_ISREG(st->st_mode) && refuse_sticky(o->path, st, msg, msg_size) != 0))) {
        return -1;
    }
    if (!exists || S_ISREG(st->st_mode)) {
        mode_t mode;
        sigset_t old;
        block_fatal(&old); /* no signal between its creation and track */
        fd = make_temp(o->path, &o->tmp, msg, msg_size);
        if (fd >= 0) {
            track(o->tmp);
        }
        restore_mask(&old);
        if (fd < 0) {
            return -1;
        }
        if (exists) {
            mode = st->st_mode & 07777;
        } else {
            const mode_t um = umask(0);
            umask(um);
            mode = (mode_t)(0666 & ~um);
        }
        (void)fchmod(fd, mode); /* mkstemp makes it 0600 */
        return fd;
    }
    /* a device, FIFO or terminal: write to it, never replace it */
    fd = open(o->path, O_WRONLY | O_NOCTTY);
    if (fd < 0) {
        snprintf(msg, msg_size, "%s: cannot open for writing: %s", o->path, strerror(errno));
    }
    return fd;
}

int ps_out_open(ps_out *o, const char *path, char *msg, size_t msg_size)
{
    struct stat st;
    int exists, fd, fd_of;
    memset(o, 0, sizeof *o);
    if (resolve(path, &o->path, &exists, &st, &fd_of, msg, msg_size) != 0) {
        return -1;
    }
    fd = fd_of >= 0 ? copy_fd(o->path, fd_of, &st, msg, msg_size)
                    : open_target(o, exists, &st, msg, msg_size);
    if (fd < 0) {
        free(o->path);
        o->path = NULL;
        return -1;
    }
    o->f = fdopen(fd, "w");
    if (o->f == NULL) {
        snprintf(msg, msg_size, "%s: cannot open: %s", o->path, strerror(errno));
        close(fd);
        ps_out_abort(o);
        return -1;
    }
    return 0;
}

static void release(ps_out *o)
{
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    o->f = NULL;
}

int ps_out_commit(ps_out *o, char *msg, size_t msg_size)
{
    int bad, err;
    errno = 0;
    bad = fflush(o->f) != 0 || ferror(o->f);
    err = errno;
    /* the new file's data on the disk before the rename makes it the file:
     * a crash then leaves the old file or the whole new one */
    if (!bad && o->tmp != NULL && fsync(fileno(o->f)) != 0) {
        bad = 1;
        err = errno;
    }
    if (fclose(o->f) != 0 && !bad) {
        bad = 1;
        err = errno;
    }
    o->f = NULL;
    if (bad) {
        snprintf(msg, msg_size, "%s: write error: %s", o->path,
                 err != 0 ? strerror(err) : "unknown");
        ps_out_abort(o);
        return -1;
    }
    if (o->tmp != NULL && rename(o->tmp, o->path) != 0) {
        snprintf(msg, msg_size, "%s: cannot rename the new file into place: %s", o->path,
                 strerror(errno));
        ps_out_abort(o);
        return -1;
    }
    if (o->tmp != NULL) {
        untrack(o->tmp);
    }
    release(o);
    return 0;
}

void ps_out_abort(ps_out *o)
{
    if (o->f != NULL) {
        fclose(o->f);
    }
    if (o->tmp != NULL) {
        unlink(o->tmp);
        untrack(o->tmp);
    }
    release(o);
}

int ps_out_check(const char *path, char *msg, size_t msg_size)
{
    struct stat st;
    char *p, *tmp;
    int exists, fd, fd_of;
    if (resolve(path, &p, &exists, &st, &fd_of, msg, msg_size) != 0) {
        return -1;
    }
    if (fd_of >= 0) {
        const int rc = refuse_fd(p, fd_of, &st, msg, msg_size);
        free(p);
        return rc;
    }
    if (exists && (refuse_kind(p, &st, msg, msg_size) != 0 ||
                   (S_ISREG(st.st_mode) && refuse_sticky(p, &st, msg, msg_size) != 0))) {
        free(p);
        return -1;
    }
    if (exists && !S_ISREG(st.st_mode)) {
        if (access(p, W_OK) != 0) {
            snprintf(msg, msg_size, "%s: cannot write: %s", p, strerror(errno));
            free(p);
            return -1;
        }
        free(p);
        return 0;
    }
    {
        sigset_t old;
        block_fatal(&old); /* the probe file never outlives a signal */
        fd = make_temp(p, &tmp, msg, msg_size);
        if (fd >= 0) {
            close(fd);
            unlink(tmp);
            free(tmp);
        }
        restore_mask(&old);
    }
    free(p);
    return fd < 0 ? -1 : 0;
}

int ps_out_own_fd(const char *path)
{
    struct stat st;
    char *p, msg[16];
    int exists, fd_of;
    if (resolve(path, &p, &exists, &st, &fd_of, msg, sizeof msg) != 0) {
        return -1;
    }
    free(p);
    return fd_of;
}

int ps_out_dup_own(const char *path, char *msg, size_t msg_size)
{
    struct stat st;
    char *p;
    int exists, fd_of, fd;
    if (resolve(path, &p, &exists, &st, &fd_of, msg, msg_size) != 0) {
        return -1; /* the open that follows names the fault */
    }
    fd = fd_of < 0 ? -1 : copy_fd(p, fd_of, &st, msg, msg_size);
    free(p);
    return fd_of < 0 ? -1 : (fd < 0 ? -2 : fd);
}

int ps_out_is_stdout(const char *path)
{
    struct stat o, p;
    if (strcmp(path, "-") == 0) {
        return 1;
    }
    return fstat(STDOUT_FILENO, &o) == 0 && !S_ISCHR(o.st_mode) && stat(path, &p) == 0 &&
           o.st_dev == p.st_dev && o.st_ino == p.st_ino;
}

int ps_out_same_file(const char *out_path, const char *in_path)
{
    struct stat in_st, out_st;
    char *p, msg[16];
    int exists, same, fd_of;
    if (in_path == NULL || stat(in_path, &in_st) != 0) {
        return 0;
    }
    if (resolve(out_path, &p, &exists, &out_st, &fd_of, msg, sizeof msg) != 0) {
        return 0;
    }
    same = exists && out_st.st_dev == in_st.st_dev && out_st.st_ino == in_st.st_ino;
    free(p);
    return same;
}

/* The folder of a resolved path that does not exist (stat), and its last
 * component. 0, or -1 if the folder cannot be examined. */
static int folder_of(const char *p, struct stat *dir_st, const char **base)
{
    const char *slash = strrchr(p, '/');
    int rc;
    if (slash == NULL) {
        *base = p;
        return stat(".", dir_st);
    }
    *base = slash + 1;
    if (slash == p) {
        return stat("/", dir_st);
    }
    {
        char *dir = dup_str(p);
        if (dir == NULL) {
            return -1;
        }
        dir[slash - p] = '\0';
        rc = stat(dir, dir_st);
        free(dir);
    }
    return rc;
}

int ps_out_same_output(const char *a_path, const char *b_path)
{
    struct stat a_st, b_st;
    char *a = NULL, *b = NULL, msg[16];
    int a_exists = 0, b_exists = 0, same = 0, fd_of;
    if (resolve(a_path, &a, &a_exists, &a_st, &fd_of, msg, sizeof msg) != 0) {
        return 0;
    }
    if (resolve(b_path, &b, &b_exists, &b_st, &fd_of, msg, sizeof msg) != 0) {
        free(a);
        return 0;
    }
    if (a_exists && b_exists) {
        same = a_st.st_dev == b_st.st_dev && a_st.st_ino == b_st.st_ino;
    } else if (!a_exists && !b_exists) {
        const char *a_base, *b_base;
        if (folder_of(a, &a_st, &a_base) == 0 && folder_of(b, &b_st, &b_base) == 0) {
            same = a_st.st_dev == b_st.st_dev && a_st.st_ino == b_st.st_ino &&
                   strcmp(a_base, b_base) == 0;
        }
    }
    free(a);
    free(b);
    return same;
}

int ps_out_stdout_status(int rc, const char *cmd)
{
    int bad, err;
    errno = 0;
    bad = fflush(stdout) != 0 || ferror(stdout);
    err = errno;
    if (!bad) {
        return rc;
    }
    fprintf(stderr, "pedalsim %s: standard output: write error: %s\n", cmd,
            err != 0 ? strerror(err) : "unknown");
    return rc != 0 ? rc : 1;
}
