// phongrast::mpi — sort-last rendering over MPI: the same image as one process.
//
// Every rank of a communicator renders its share of the scene's triangles
// with the normal tiled Renderer into a frame of its own; the partial frames
// are then composited by binary swap and gathered on rank 0 (link
// phongrast::mpi, which exists where CMake found MPI).
//
// Exactness. One process resolves visibility with depth "less" in submission
// order, ties going to the first submitted triangle; submission order is
// (object id, triangle id). Compositing keeps, at every pixel, the smallest
// key (window depth, object id, triangle id), compared lexicographically, with
// the background as (1, 0, 0): that is the same rule, so colour, depth and ids
// equal the single-process frame byte for byte at any rank count, provided
// each rank shades its pixels as one process would. makeShare() sees to that:
// a rank's meshes are its triangle ranges of the meshes *as drawn* (normals
// averaged over the whole mesh, crease splits included), and the rank's scene
// keeps the whole scene's camera, lights, background and bounding sphere (the
// quick-look camera and lights are fitted to it). Colour is composited in the
// target's final format (8-bit or float): the winner's bytes are the ones the
// single process writes.
//
// Collective calls: every rank of the communicator calls them together. An
// Error on any rank (a bad scene, memory) reaches every rank: each throws
// Error with the first failing rank's message, so that no rank waits for
// one that gave up.
#pragma once

#include "phongrast/error.h"
#include "phongrast/export.h"
#include "phongrast/load_scene.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/render.h"
#include "phongrast/target.h"

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace phongrast::mpi {

// Triangles first .. first + count - 1 of the whole scene's mesh `mesh`.
struct MeshPiece {
    std::size_t mesh = 0;
    std::uint64_t first = 0, count = 0;
};

// Rank `rank` of `ranks`'s pieces: the triangles of every mesh in submission
// order, cut into `ranks` contiguous runs of floor(T (r + 1) / P) -
// floor(T r / P) triangles (T the total), so counts differ by at most one and
// a run may span meshes or part of one. A rank gets no piece when T < P.
PHONGRAST_API std::vector<MeshPiece> shareOf(std::span<const std::uint64_t> trianglesPerMesh, int rank, int ranks);

// The scene one rank draws and how its ids map back to the whole scene's.
struct SceneShare {
    Scene scene;                    // one mesh per piece, in piece order
    std::vector<MeshPiece> pieces;  // scene.meshes[i] is pieces[i]
    std::uint64_t sceneTriangles = 0; // the whole scene's
    bool loadedWhole = true;          // false: only the share was made or read (loadShare)
};

// Builds a rank's scene from the whole scene: each piece's triangles of the
// mesh as drawn, with only the vertices they use (renumbered in order of
// first use; per-vertex work is the same arithmetic on the same values), and
// the whole scene's camera, lights, background and bounding sphere.
PHONGRAST_API SceneShare makeShare(const PreparedScene& whole, std::vector<MeshPiece> pieces);

// Rank `rank` of `ranks`'s share of SCENE (as loadScene names it), holding as
// little of the rest as the source allows (phongrast/scene_piece.h): of a
// procedural scene or a PLY file whose vertices have normals, only the
// share's triangles are made or kept (a PLY's every vertex is read, for the
// bounding sphere); any other scene is loaded whole, prepared and cut by
// makeShare. Either way the share is the one makeShare cuts from the whole
// scene, and renders the same pixels. Not collective (wrap it in
// collectively()); LoadOptions' budget counts what this rank holds.
PHONGRAST_API SceneShare loadShare(const std::string& scene, int width, int height, const LoadOptions& options,
                                   int rank, int ranks);

// Which planes rank 0 wants. Only these travel in the final gather; depth and
// ids travel during the swap regardless, as they are the compositing key.
struct PlaneRequest {
    bool color = true;
    PixelFormat colorFormat = PixelFormat::Rgba8;
    bool depth = false;
    bool ids = false; // triangle and object ids together
};

// What one distributed frame cost on this rank. Bytes are payload (headers
// of a few words per message are not counted).
struct CompositeStats {
    double msRender = 0;    // this rank's share, by the tiled Renderer
    double msComposite = 0; // fold (P not a power of two) and binary swap
    double msGather = 0;    // the final gather on rank 0
    std::uint64_t bytesSent = 0, bytesReceived = 0; // swap and gather together
    std::uint64_t activePixels = 0;                 // pixels this rank's triangles won
    int steps = 0;                                  // exchanges this rank took part in
};

class PHONGRAST_API DistributedRenderer {
public:
    // comm is duplicated (the renderer's messages never meet the caller's).
    // Collective.
    DistributedRenderer(MPI_Comm comm, const RenderOptions& options);
    ~DistributedRenderer();
    DistributedRenderer(const DistributedRenderer&) = delete;
    DistributedRenderer& operator=(const DistributedRenderer&) = delete;

    int rank() const;
    int ranks() const;

    // One frame, collective. share is this rank's (makeShare); wanted must be
    // the same on every rank. On rank 0, rootTarget receives the planes
    // wanted (it must have them, colour in wanted.colorFormat); other ranks
    // ignore it. Throws Error on every rank when one fails (see above).
    void render(const SceneShare& share, const PlaneRequest& wanted, const RenderTarget& rootTarget,
                CompositeStats* stats = nullptr);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// The Error every rank throws when one failed (agreeOnErrors): a program
// that catches it knows that all ranks did, and may end normally.
class PHONGRAST_API RankError : public Error {
public:
    using Error::Error;
};

// Runs f on every rank and then agrees: when it threw on any rank, every rank
// throws Error "rank R: <message>" of the lowest failing rank (with how many
// others failed). Collective; for the phases a program runs before and after
// the frame (loading, writing).
PHONGRAST_API void agreeOnErrors(MPI_Comm comm, const std::string* localError);

template <class F> void collectively(MPI_Comm comm, F&& f)
{
    std::string error;
    bool failed = false;
    try {
        f();
    } catch (const std::bad_alloc&) {
        error = "out of memory";
        failed = true;
    } catch (const std::exception& e) {
        error = e.what();
        failed = true;
    }
    agreeOnErrors(comm, failed ? &error : nullptr);
}

} // namespace phongrast::mpi
