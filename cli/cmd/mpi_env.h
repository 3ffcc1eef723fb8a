/*
 * Whether this process was started by an MPI launcher (mpirun, mpiexec, Slurm
 * srun), from the environment the launcher sets, so that a chute built without MPI can say
 * so instead of running the same study R times into the same directory.
 */
#ifndef CLI_MPI_ENV_H
#define CLI_MPI_ENV_H

/* The job's process count from OMPI_COMM_WORLD_SIZE (Open MPI) or PMI_SIZE (MPICH, Slurm); 1 when neither is set. */
int mpi_env_size(void);

#endif
