/* main.c - pedalsim-host-ref: runs the portable application on the host
 * (host_ref.h) exactly as the Cortex-M7 image runs it. */
#include <stdio.h>

#include "app.h"
#include "host_ref.h"
#include "pedalsim/error.h"
#include "pedalsim/port.h"

int main(int argc, char **argv)
{
    int status;
    if (ps_host_set_cmdline(argc, argv) != PS_OK) {
        fprintf(stderr, "pedalsim-host-ref: command line longer than %u bytes\n",
                PS_HOST_CMDLINE_MAX);
        return PS_APP_EXIT_USAGE;
    }
    if (ps_port_init() != PS_OK) {
        fprintf(stderr, "pedalsim-host-ref: port initialisation failed\n");
        return PS_APP_EXIT_FAIL;
    }
    status = ps_app_main(ps_port_cmdline());
    printf("# host-ref exit %d\n", status);
    ps_port_exit(status);
}
