/* mpi_counts.c: counts the MPI calls of a run, for benchmarks/decomposition.py.
 *
 * A PMPI interposer, loaded with LD_PRELOAD (built by decomposition.py with mpicc into
 * its work folder): every point-to-point send and every collective is counted, with the
 * bytes it sends, and MPI_Finalize writes one line per call kind into
 * $MPI_COUNTS_PREFIX.<rank> ("kind calls bytes"). OpenFOAM v1912 sends its halo
 * exchanges (processor patches) non-blocking (MPI_Isend), its gathers and scatters
 * with blocking sends (MPI_Send, MPI_Bsend) or MPI_Gatherv, MPI_Scatterv and
 * MPI_Alltoall(v), and reduces scalars with MPI_Allreduce. Bytes are those a rank
 * sends (to every other rank for the all-to-all kinds).
 * Runs of two lengths, differenced, give the counts per time step.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

enum { ISEND, SEND, BSEND, SSEND, ALLREDUCE, REDUCE, BCAST, ALLTOALL, ALLTOALLV, ALLGATHER,
       ALLGATHERV, GATHER, GATHERV, SCATTER, SCATTERV, BARRIER, KINDS };
static const char *names[KINDS] = {"Isend", "Send", "Bsend", "Ssend", "Allreduce",
    "Reduce", "Bcast", "Alltoall", "Alltoallv", "Allgather", "Allgatherv", "Gather",
    "Gatherv", "Scatter", "Scatterv", "Barrier"};
static long long calls[KINDS], bytes[KINDS];

static int comm_size(MPI_Comm comm)
{
    int size = 1;
    PMPI_Comm_size(comm, &size);
    return size;
}

/* Elements a rank sends with per-destination counts (the v collectives) */
static int sum_counts(const int *counts, MPI_Comm comm)
{
    int total = 0;
    if (counts == NULL) return 0;
    for (int i = 0, n = comm_size(comm); i < n; ++i) total += counts[i];
    return total;
}

static void count(int kind, int n, MPI_Datatype type)
{
    int size = 0;
    if (type != MPI_DATATYPE_NULL) PMPI_Type_size(type, &size);
    calls[kind] += 1;
    bytes[kind] += (long long)n * size;
}

int MPI_Isend(const void *buf, int n, MPI_Datatype t, int dest, int tag, MPI_Comm comm,
              MPI_Request *req)
{ count(ISEND, n, t); return PMPI_Isend(buf, n, t, dest, tag, comm, req); }

int MPI_Send(const void *buf, int n, MPI_Datatype t, int dest, int tag, MPI_Comm comm)
{ count(SEND, n, t); return PMPI_Send(buf, n, t, dest, tag, comm); }

int MPI_Bsend(const void *buf, int n, MPI_Datatype t, int dest, int tag, MPI_Comm comm)
{ count(BSEND, n, t); return PMPI_Bsend(buf, n, t, dest, tag, comm); }

int MPI_Ssend(const void *buf, int n, MPI_Datatype t, int dest, int tag, MPI_Comm comm)
{ count(SSEND, n, t); return PMPI_Ssend(buf, n, t, dest, tag, comm); }

int MPI_Allreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm comm)
{ count(ALLREDUCE, n, t); return PMPI_Allreduce(s, r, n, t, op, comm); }

int MPI_Reduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, int root,
               MPI_Comm comm)
{ count(REDUCE, n, t); return PMPI_Reduce(s, r, n, t, op, root, comm); }

int MPI_Bcast(void *buf, int n, MPI_Datatype t, int root, MPI_Comm comm)
{ count(BCAST, n, t); return PMPI_Bcast(buf, n, t, root, comm); }

int MPI_Alltoall(const void *s, int n, MPI_Datatype t, void *r, int rn, MPI_Datatype rt,
                 MPI_Comm comm)
{ count(ALLTOALL, n * comm_size(comm), t); return PMPI_Alltoall(s, n, t, r, rn, rt, comm); }

int MPI_Alltoallv(const void *s, const int *sc, const int *sd, MPI_Datatype t, void *r,
                  const int *rc, const int *rd, MPI_Datatype rt, MPI_Comm comm)
{
    count(ALLTOALLV, sum_counts(sc, comm), t);
    return PMPI_Alltoallv(s, sc, sd, t, r, rc, rd, rt, comm);
}

int MPI_Allgather(const void *s, int n, MPI_Datatype t, void *r, int rn, MPI_Datatype rt,
                  MPI_Comm comm)
{ count(ALLGATHER, n * comm_size(comm), t); return PMPI_Allgather(s, n, t, r, rn, rt, comm); }

int MPI_Allgatherv(const void *s, int n, MPI_Datatype t, void *r, const int *rc,
                   const int *rd, MPI_Datatype rt, MPI_Comm comm)
{ count(ALLGATHERV, n * comm_size(comm), t); return PMPI_Allgatherv(s, n, t, r, rc, rd, rt, comm); }

int MPI_Gather(const void *s, int n, MPI_Datatype t, void *r, int rn, MPI_Datatype rt,
               int root, MPI_Comm comm)
{ count(GATHER, n, t); return PMPI_Gather(s, n, t, r, rn, rt, root, comm); }

int MPI_Gatherv(const void *s, int n, MPI_Datatype t, void *r, const int *rc, const int *rd,
                MPI_Datatype rt, int root, MPI_Comm comm)
{ count(GATHERV, n, t); return PMPI_Gatherv(s, n, t, r, rc, rd, rt, root, comm); }

int MPI_Scatter(const void *s, int n, MPI_Datatype t, void *r, int rn, MPI_Datatype rt,
                int root, MPI_Comm comm)
{ count(SCATTER, n, t); return PMPI_Scatter(s, n, t, r, rn, rt, root, comm); }

int MPI_Scatterv(const void *s, const int *sc, const int *sd, MPI_Datatype t, void *r, int rn,
                 MPI_Datatype rt, int root, MPI_Comm comm)
{
    int rank = 0;
    PMPI_Comm_rank(comm, &rank);
    count(SCATTERV, rank == root ? sum_counts(sc, comm) : 0, t);
    return PMPI_Scatterv(s, sc, sd, t, r, rn, rt, root, comm);
}

int MPI_Barrier(MPI_Comm comm)
{ count(BARRIER, 0, MPI_DATATYPE_NULL); return PMPI_Barrier(comm); }

int MPI_Finalize(void)
{
    const char *prefix = getenv("MPI_COUNTS_PREFIX");
    if (prefix != NULL) {
        int rank = 0;
        char path[4096];
        PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
        snprintf(path, sizeof path, "%s.%d", prefix, rank);
        FILE *out = fopen(path, "w");
        if (out != NULL) {
            for (int k = 0; k < KINDS; ++k)
                fprintf(out, "%s %lld %lld\n", names[k], calls[k], bytes[k]);
            fclose(out);
        }
    }
    return PMPI_Finalize();
}
