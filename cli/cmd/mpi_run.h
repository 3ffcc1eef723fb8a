/*
 * `chute mc` over MPI ranks (built with CHUTE_WITH_MPI; mpi_run.c is compiled into
 * the program only, so the rest of the tool and its tests build without MPI).
 *
 * Rank 0 hands out blocks of samples from a queue: each other rank asks for a block, runs
 * it with its own threads (chute_mc_run_range, the same bits as a whole run), sends the
 * results back and asks again, so ranks that finish early take more. Rank 0 runs blocks too
 * and serves the requests from its progress callback (every few ms, on its main thread:
 * MPI_THREAD_FUNNELED). Rank 0 alone writes files. Every rank checks its fingerprint of the
 * run against rank 0's (another config or build on some node is refused).
 */
#ifndef CLI_MPI_RUN_H
#define CLI_MPI_RUN_H

/* The program's main under an MPI launcher: initialises MPI, runs the command, finalises. */
int mpi_main(int argc, char **argv, int (*command)(int, char **));

#endif
