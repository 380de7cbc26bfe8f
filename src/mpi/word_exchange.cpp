#include "mpi/word_exchange.h"

#include <algorithm>

namespace phongrast::mpi {
namespace {

constexpr std::uint64_t kChunkWords = std::uint64_t(1) << 28; // 1 GiB

int chunk(std::uint64_t total, std::uint64_t done) { return int(std::min(kChunkWords, total - done)); }

} // namespace

void exchangeWords(MPI_Comm comm, int partner, int tag, const std::vector<std::uint32_t>& out,
                   std::vector<std::uint32_t>& in)
{
    std::uint64_t outWords = out.size(), inWords = 0;
    MPI_Sendrecv(&outWords, 1, MPI_UINT64_T, partner, tag, &inWords, 1, MPI_UINT64_T, partner, tag, comm,
                 MPI_STATUS_IGNORE);
    in.resize(std::size_t(inWords));
    std::uint64_t sent = 0, received = 0;
    while (sent < outWords || received < inWords) {
        const int s = chunk(outWords, sent), r = chunk(inWords, received);
        MPI_Sendrecv(out.data() + sent, s, MPI_UINT32_T, partner, tag, in.data() + received, r, MPI_UINT32_T,
                     partner, tag, comm, MPI_STATUS_IGNORE);
        sent += std::uint64_t(s);
        received += std::uint64_t(r);
    }
}

void sendWords(MPI_Comm comm, int to, int tag, const std::vector<std::uint32_t>& out)
{
    std::uint64_t words = out.size();
    MPI_Send(&words, 1, MPI_UINT64_T, to, tag, comm);
    for (std::uint64_t sent = 0; sent < words;) {
        const int s = chunk(words, sent);
        MPI_Send(out.data() + sent, s, MPI_UINT32_T, to, tag, comm);
        sent += std::uint64_t(s);
    }
}

void receiveWords(MPI_Comm comm, int from, int tag, std::vector<std::uint32_t>& in)
{
    std::uint64_t words = 0;
    MPI_Recv(&words, 1, MPI_UINT64_T, from, tag, comm, MPI_STATUS_IGNORE);
    in.resize(std::size_t(words));
    for (std::uint64_t received = 0; received < words;) {
        const int r = chunk(words, received);
        MPI_Recv(in.data() + received, r, MPI_UINT32_T, from, tag, comm, MPI_STATUS_IGNORE);
        received += std::uint64_t(r);
    }
}

} // namespace phongrast::mpi
