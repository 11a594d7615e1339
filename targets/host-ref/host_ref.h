/*
 * host_ref.h - the host twin of the Cortex-M7 image (targets/host-ref):
 * the portable application (targets/replay) on a POSIX host through
 * port_host.c, printing the same lines as the image under QEMU.
 *
 * Usage: pedalsim-host-ref [COMMAND [ARGS]]   (commands: targets/replay/app.h)
 * Exit status: the application's (0 ok, 1 a check failed, 2 bad command
 * line, hello's STATUS), 70 a core assertion; 1 also when standard output
 * could not be written (the error is named on stderr), 2 for a command
 * line over PS_HOST_CMDLINE_MAX bytes.
 */
#ifndef PS_HOST_REF_H
#define PS_HOST_REF_H

/* Same status as the image's PS_CM7_EXIT_ASSERT, so both fail alike. */
#define PS_HOST_EXIT_ASSERT 70

/* The longest command line (argv[1..] joined by single spaces), bytes. */
#define PS_HOST_CMDLINE_MAX 1023u

/* Join argv[1..] with single spaces into the command line the application
 * reads through ps_port_cmdline(). PS_OK or PS_ERR_LENGTH (longer than
 * PS_HOST_CMDLINE_MAX; the line is then ""). */
int ps_host_set_cmdline(int argc, char **argv);

#endif /* PS_HOST_REF_H */
