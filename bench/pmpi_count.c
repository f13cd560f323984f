/* MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Counts the global collectives a run makes (MPI's profiling interface, loaded with
   LD_PRELOAD): every MPI_Allreduce, and all collectives together, on rank 0; written at
   MPI_Finalize to the file $MCA_PMPI_OUT as "allreduce N" and "collectives N". */

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

static long allreduce_calls, collective_calls;

#define COUNT(name, ...)            \
  {                                 \
    collective_calls++;             \
    return PMPI_##name(__VA_ARGS__); \
  }

int MPI_Allreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  allreduce_calls++;
  COUNT(Allreduce, s, r, n, t, op, c)
}
int MPI_Iallreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c,
                   MPI_Request *q)
{
  allreduce_calls++;
  COUNT(Iallreduce, s, r, n, t, op, c, q)
}
int MPI_Reduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, int root, MPI_Comm c)
    COUNT(Reduce, s, r, n, t, op, root, c)
int MPI_Bcast(void *b, int n, MPI_Datatype t, int root, MPI_Comm c) COUNT(Bcast, b, n, t, root, c)
int MPI_Barrier(MPI_Comm c) COUNT(Barrier, c)
int MPI_Allgather(const void *s, int ns, MPI_Datatype ts, void *r, int nr, MPI_Datatype tr,
                  MPI_Comm c) COUNT(Allgather, s, ns, ts, r, nr, tr, c)
int MPI_Allgatherv(const void *s, int ns, MPI_Datatype ts, void *r, const int *nr,
                   const int *d, MPI_Datatype tr, MPI_Comm c)
    COUNT(Allgatherv, s, ns, ts, r, nr, d, tr, c)
int MPI_Gather(const void *s, int ns, MPI_Datatype ts, void *r, int nr, MPI_Datatype tr,
               int root, MPI_Comm c) COUNT(Gather, s, ns, ts, r, nr, tr, root, c)
int MPI_Gatherv(const void *s, int ns, MPI_Datatype ts, void *r, const int *nr, const int *d,
                MPI_Datatype tr, int root, MPI_Comm c)
    COUNT(Gatherv, s, ns, ts, r, nr, d, tr, root, c)
int MPI_Scatter(const void *s, int ns, MPI_Datatype ts, void *r, int nr, MPI_Datatype tr,
                int root, MPI_Comm c) COUNT(Scatter, s, ns, ts, r, nr, tr, root, c)
int MPI_Alltoall(const void *s, int ns, MPI_Datatype ts, void *r, int nr, MPI_Datatype tr,
                 MPI_Comm c) COUNT(Alltoall, s, ns, ts, r, nr, tr, c)
int MPI_Scan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
    COUNT(Scan, s, r, n, t, op, c)
int MPI_Exscan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
    COUNT(Exscan, s, r, n, t, op, c)

int MPI_Finalize(void)
{
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char *path = getenv("MCA_PMPI_OUT");
  if (rank == 0 && path) {
    FILE *fp = fopen(path, "w");
    if (fp) {
      fprintf(fp, "allreduce %ld\ncollectives %ld\n", allreduce_calls, collective_calls);
      fclose(fp);
    }
  }
  return PMPI_Finalize();
}
