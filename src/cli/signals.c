/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SIGINT/SIGTERM set a flag that long loops poll, so a run can checkpoint and stop cleanly. */
#include <signal.h>
#include <string.h>

#include "cli.h"

volatile sig_atomic_t cli_signal_flag = 0;

static void on_signal(int sig)
{
    if (cli_signal_flag) {
        /* Second signal (e.g. Ctrl-C while the checkpoint is written): die as usual. */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    cli_signal_flag = sig;
}

void cli_signals_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int cli_interrupted(void)
{
    return (int)cli_signal_flag;
}
