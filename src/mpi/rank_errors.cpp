// An error on one rank, made every rank's: all ranks meet here, learn who
// failed and throw the same Error, so that none waits for a rank that gave up.
#include "phongrast/mpi_render.h"

#include "phongrast/error.h"

namespace phongrast::mpi {

void agreeOnErrors(MPI_Comm comm, const std::string* localError)
{
    int rank = 0, ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &ranks);
    const int failed = localError ? 1 : 0;
    int failures = 0;
    MPI_Allreduce(&failed, &failures, 1, MPI_INT, MPI_SUM, comm);
    if (failures == 0) return;
    // The lowest failing rank tells its message to all.
    int reporter = failed ? rank : ranks;
    MPI_Allreduce(MPI_IN_PLACE, &reporter, 1, MPI_INT, MPI_MIN, comm);
    int length = rank == reporter ? int(std::min<std::size_t>(localError->size(), 1 << 20)) : 0;
    MPI_Bcast(&length, 1, MPI_INT, reporter, comm);
    std::string message(std::size_t(length), '\0');
    if (rank == reporter) message.assign(localError->data(), std::size_t(length));
    MPI_Bcast(message.data(), length, MPI_CHAR, reporter, comm);
    std::string what = "rank " + std::to_string(reporter) + ": " + message;
    if (failures > 1)
        what += " (and " + std::to_string(failures - 1) + " other rank" + (failures > 2 ? "s" : "") + " failed)";
    throw RankError(what);
}

} // namespace phongrast::mpi
