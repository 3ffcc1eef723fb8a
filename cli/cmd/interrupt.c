/* Signal handling: see interrupt.h. */
#include "interrupt.h"
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "outfile.h"

static _Atomic(chute_mc *) watched;
static _Atomic(chute_sim *) watched_sim;
static volatile sig_atomic_t requested; /* the first signal's number, 0 before */
static int installed;

static const int handled[] = {SIGINT, SIGTERM, SIGHUP};

static void on_signal(int sig)
{
    if (requested) {
        /* The second one: no more saving. Remove the temporaries, then die of the signal. */
        out_signal_cleanup();
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    requested = sig;
    chute_mc *mc = atomic_load(&watched);
    if (mc) chute_mc_cancel(mc);
    chute_sim *sim = atomic_load(&watched_sim);
    if (sim) chute_sim_interrupt(sim); /* one atomic store: safe in a signal handler */
    static const char msg[] = "\nchute: interrupted: finishing the samples in flight and saving (Ctrl-C again to abort)\n";
    ssize_t r = write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)r;
}

void interrupt_install(void)
{
    if (installed) return;
    installed = 1;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART; /* a write to a pipe in progress goes on instead of failing with EINTR */
    sigemptyset(&sa.sa_mask);
    /* One handler at a time: a SIGTERM arriving inside the SIGINT handler waits for it. */
    for (size_t i = 0; i < sizeof handled / sizeof handled[0]; i++) sigaddset(&sa.sa_mask, handled[i]);
    for (size_t i = 0; i < sizeof handled / sizeof handled[0]; i++) {
        struct sigaction old;
        /* nohup's ignored SIGHUP stays ignored. (SIGINT is ignored in every background job of a
         * non-interactive shell: an explicit kill -INT must still stop the run and save.) */
        if (handled[i] == SIGHUP && sigaction(SIGHUP, NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(handled[i], &sa, NULL);
    }
}

void interrupt_watch(chute_mc *mc)
{
    atomic_store(&watched, mc);
    /* A signal that came before the run was registered still cancels it. */
    if (mc && requested) chute_mc_cancel(mc);
}

void interrupt_watch_sim(chute_sim *sim)
{
    atomic_store(&watched_sim, sim);
    if (sim && requested) chute_sim_interrupt(sim);
}

int interrupt_requested(void) { return requested != 0; }

const char *interrupt_name(void)
{
    switch (requested) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "";
    }
}

int interrupt_before_run(const char *cmd)
{
    if (!requested) return 0;
    fprintf(stderr, "chute %s: interrupted (%s) before the run started: nothing written\n", cmd, interrupt_name());
    return 1;
}
