// Messages of 32-bit words between two ranks, of any length: the length goes
// first, then the words in chunks of at most 2^28 (MPI counts are ints).
#pragma once

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace phongrast::mpi {

// Sends `out` to partner and receives partner's message into `in`, at once.
void exchangeWords(MPI_Comm comm, int partner, int tag, const std::vector<std::uint32_t>& out,
                   std::vector<std::uint32_t>& in);
void sendWords(MPI_Comm comm, int to, int tag, const std::vector<std::uint32_t>& out);
void receiveWords(MPI_Comm comm, int from, int tag, std::vector<std::uint32_t>& in);

} // namespace phongrast::mpi
