#include "mpi/pixel_runs.h"

#include "phongrast/error.h"

#include <cstring>

namespace phongrast::mpi {
namespace {

std::uint32_t bitsOf(float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

float floatOf(std::uint32_t u)
{
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

// The runs of active pixels of [range), appended to out after their count.
std::size_t appendRuns(const PartialFrame& frame, PixelRange range, std::vector<std::uint32_t>& out)
{
    out.push_back(0);
    std::size_t runs = 0, active = 0;
    for (std::size_t i = range.begin; i < range.end;) {
        if (frame.objectIds[i] == 0) {
            ++i;
            continue;
        }
        const std::size_t start = i;
        while (i < range.end && frame.objectIds[i] != 0) ++i;
        out.push_back(std::uint32_t(start - range.begin));
        out.push_back(std::uint32_t(i - start));
        ++runs;
        active += i - start;
    }
    out[0] = std::uint32_t(runs);
    return active;
}

// Calls f(pixel index, record) for every record of a message over [range).
template <class F>
void forEachRecord(const std::vector<std::uint32_t>& message, PixelRange range, std::size_t recordWords, F&& f)
{
    if (message.empty()) throw Error("mpi: an empty compositing message");
    const std::size_t runs = message[0];
    if (message.size() < 1 + 2 * runs) throw Error("mpi: a compositing message shorter than its runs");
    const std::uint32_t* record = message.data() + 1 + 2 * runs;
    const std::uint32_t* const end = message.data() + message.size();
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = message[1 + 2 * r], length = message[2 + 2 * r];
        if (start + length > range.size() || std::size_t(end - record) < length * recordWords)
            throw Error("mpi: a compositing message's run passes its range or its records");
        for (std::size_t i = range.begin + start; i < range.begin + start + length; ++i, record += recordWords)
            f(i, record);
    }
}

std::size_t finalWords(const PartialFrame& frame, const PlaneRequest& wanted)
{
    return frame.colorWords + (wanted.depth ? 1 : 0) + (wanted.ids ? 2 : 0);
}

// A pixel of a target, for any rowBytes.
template <class T> T* at(const PlaneView& plane, std::size_t rowBytes, std::size_t x, std::size_t y)
{
    return reinterpret_cast<T*>(static_cast<std::byte*>(plane.data) + y * rowBytes + x * sizeof(T));
}

} // namespace

std::size_t encodeForCompositing(const PartialFrame& frame, PixelRange range, std::vector<std::uint32_t>& out)
{
    out.clear();
    const std::size_t active = appendRuns(frame, range, out);
    const std::size_t words = 3 + frame.colorWords, runs = out[0];
    out.reserve(out.size() + active * words);
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = range.begin + out[1 + 2 * r], length = out[2 + 2 * r];
        for (std::size_t i = start; i < start + length; ++i) {
            out.push_back(bitsOf(frame.depth[i]));
            out.push_back(frame.objectIds[i]);
            out.push_back(frame.triangleIds[i]);
            for (std::size_t c = 0; c < frame.colorWords; ++c) out.push_back(frame.color[i * frame.colorWords + c]);
        }
    }
    return active;
}

void mergeComposited(PartialFrame& frame, PixelRange range, const std::vector<std::uint32_t>& message)
{
    const std::size_t cw = frame.colorWords;
    forEachRecord(message, range, 3 + cw, [&](std::size_t i, const std::uint32_t* rec) {
        // The single process's rule: smaller depth wins, a tie goes to the
        // first submitted triangle, (object id, triangle id) in order. The
        // background is (1, 0, 0): a triangle at depth 1 never wins over it,
        // as it never passes "less" against a cleared depth of 1.
        const float d = floatOf(rec[0]), mine = frame.depth[i];
        const bool wins = d < mine || (d == mine && (rec[1] < frame.objectIds[i] ||
                                                     (rec[1] == frame.objectIds[i] && rec[2] < frame.triangleIds[i])));
        if (!wins) return;
        frame.depth[i] = d;
        frame.objectIds[i] = rec[1];
        frame.triangleIds[i] = rec[2];
        for (std::size_t c = 0; c < cw; ++c) frame.color[i * cw + c] = rec[3 + c];
    });
}

void encodeFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted,
                 std::vector<std::uint32_t>& out)
{
    out.clear();
    const std::size_t active = appendRuns(frame, range, out);
    const std::size_t runs = out[0];
    out.reserve(out.size() + active * finalWords(frame, wanted));
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = range.begin + out[1 + 2 * r], length = out[2 + 2 * r];
        for (std::size_t i = start; i < start + length; ++i) {
            for (std::size_t c = 0; c < frame.colorWords; ++c) out.push_back(frame.color[i * frame.colorWords + c]);
            if (wanted.depth) out.push_back(bitsOf(frame.depth[i]));
            if (wanted.ids) {
                out.push_back(frame.triangleIds[i]);
                out.push_back(frame.objectIds[i]);
            }
        }
    }
}

namespace {

// One pixel's planes into the target from words in final-record order.
struct FinalWriter {
    const PlaneRequest& wanted;
    const RenderTarget& target;
    std::size_t width, colorWords;

    void put(std::size_t i, const std::uint32_t* rec) const
    {
        const std::size_t x = i % width, y = i / width;
        if (colorWords) {
            std::memcpy(at<std::uint32_t>(target.color, target.color.rowBytes, x * colorWords, y), rec,
                        4 * colorWords);
            rec += colorWords;
        }
        if (wanted.depth) *at<std::uint32_t>(target.depth, target.depth.rowBytes, x, y) = *rec++;
        if (wanted.ids) {
            *at<std::uint32_t>(target.triangleIds, target.triangleIds.rowBytes, x, y) = rec[0];
            *at<std::uint32_t>(target.objectIds, target.objectIds.rowBytes, x, y) = rec[1];
        }
    }
};

} // namespace

void writeFinal(const std::vector<std::uint32_t>& message, PixelRange range, const PlaneRequest& wanted,
                const glm::vec3& background, int width, const RenderTarget& target)
{
    std::uint32_t record[6];
    const std::size_t cw = wanted.color ? backgroundWords(background, wanted.colorFormat, record) : 0;
    const FinalWriter writer{wanted, target, std::size_t(width), cw};
    std::size_t n = cw;
    if (wanted.depth) record[n++] = bitsOf(1.0f);
    if (wanted.ids) {
        record[n++] = 0;
        record[n++] = 0;
    }
    for (std::size_t i = range.begin; i < range.end; ++i) writer.put(i, record);
    forEachRecord(message, range, n, [&](std::size_t i, const std::uint32_t* rec) { writer.put(i, rec); });
}

void copyFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted, const RenderTarget& target)
{
    const FinalWriter writer{wanted, target, std::size_t(frame.width), frame.colorWords};
    std::uint32_t record[6];
    for (std::size_t i = range.begin; i < range.end; ++i) {
        std::size_t n = 0;
        for (std::size_t c = 0; c < frame.colorWords; ++c) record[n++] = frame.color[i * frame.colorWords + c];
        if (wanted.depth) record[n++] = bitsOf(frame.depth[i]);
        if (wanted.ids) {
            record[n++] = frame.triangleIds[i];
            record[n++] = frame.objectIds[i];
        }
        writer.put(i, record);
    }
}

} // namespace phongrast::mpi
