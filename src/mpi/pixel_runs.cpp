#include "mpi/pixel_runs.h"

#include "phongrast/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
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

std::size_t finalWords(const PartialFrame& frame, const PlaneRequest& wanted)
{
    return frame.colorWords + (wanted.depth ? 1 : 0) + (wanted.ids ? 2 : 0);
}

} // namespace

std::size_t encodeForCompositing(const PartialFrame& frame, PixelRange range, std::vector<std::uint32_t>& out)
{
    out.clear();
    const std::size_t active = appendRuns(frame, range, out);
    const std::size_t cw = frame.colorWords, runs = out[0], header = out.size();
    out.resize(header + active * (3 + cw));
    std::uint32_t* rec = out.data() + header;
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = range.begin + out[1 + 2 * r], length = out[2 + 2 * r];
        for (std::size_t i = start; i < start + length; ++i) {
            *rec++ = bitsOf(frame.depth[i]);
            *rec++ = frame.objectIds[i];
            *rec++ = frame.triangleIds[i];
            for (std::size_t c = 0; c < cw; ++c) *rec++ = frame.color[i * cw + c];
        }
    }
    return active;
}

namespace {

// Pixels merged per task: a 1080p frame's half is ~64 tasks, each long
// enough (~40 us) that scheduling costs little.
constexpr std::size_t kMergeGrain = 16384;

// The single process's rule: smaller depth wins, a tie goes to the first
// submitted triangle, (object id, triangle id) in order. The background is
// (1, 0, 0): a triangle at depth 1 never wins over it, as it never passes
// "less" against a cleared depth of 1.
inline void mergeOne(PartialFrame& frame, std::size_t i, const std::uint32_t* rec, std::size_t cw)
{
    const float d = floatOf(rec[0]), mine = frame.depth[i];
    const bool wins = d < mine || (d == mine && (rec[1] < frame.objectIds[i] ||
                                                 (rec[1] == frame.objectIds[i] && rec[2] < frame.triangleIds[i])));
    if (!wins) return;
    frame.depth[i] = d;
    frame.objectIds[i] = rec[1];
    frame.triangleIds[i] = rec[2];
    for (std::size_t c = 0; c < cw; ++c) frame.color[i * cw + c] = rec[3 + c];
}

} // namespace

void mergeComposited(PartialFrame& frame, PixelRange range, const std::vector<std::uint32_t>& message,
                     tbb::task_arena& workers)
{
    const std::size_t cw = frame.colorWords, words = 3 + cw;
    // Check the whole message before any pixel is touched, and number the
    // records: run r's first record is firstRecord[r]. Runs must be in order
    // and apart (as encodeForCompositing makes them), so that no two
    // workers write one pixel.
    if (message.empty()) throw Error("mpi: an empty compositing message");
    const std::size_t runs = message[0];
    if (message.size() < 1 + 2 * runs) throw Error("mpi: a compositing message shorter than its runs");
    std::vector<std::size_t> firstRecord(runs + 1, 0);
    std::size_t previousEnd = 0;
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = message[1 + 2 * r], length = message[2 + 2 * r];
        if (start < previousEnd || start + length > range.size())
            throw Error("mpi: a compositing message's runs overlap or pass its range");
        previousEnd = start + length;
        firstRecord[r + 1] = firstRecord[r] + length;
    }
    const std::size_t records = firstRecord[runs];
    if ((message.size() - 1 - 2 * runs) / words < records)
        throw Error("mpi: a compositing message's runs pass its records");
    const std::uint32_t* const base = message.data() + 1 + 2 * runs;
    // Records [begin, end): from the run holding record begin onwards.
    const auto mergeRecords = [&](std::size_t begin, std::size_t end) {
        std::size_t r = std::size_t(std::upper_bound(firstRecord.begin(), firstRecord.end(), begin) - firstRecord.begin()) - 1;
        for (std::size_t k = begin; k < end; ++r) {
            const std::size_t n = std::min(end, firstRecord[r + 1]) - k;
            const std::size_t pixel = range.begin + message[1 + 2 * r] + (k - firstRecord[r]);
            const std::uint32_t* rec = base + k * words;
            for (std::size_t j = 0; j < n; ++j, rec += words) mergeOne(frame, pixel + j, rec, cw);
            k += n;
        }
    };
    if (records <= kMergeGrain) return mergeRecords(0, records);
    workers.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, records, kMergeGrain),
                          [&](const tbb::blocked_range<std::size_t>& b) { mergeRecords(b.begin(), b.end()); });
    });
}

void encodeFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted,
                 std::vector<std::uint32_t>& out)
{
    out.clear();
    const std::size_t active = appendRuns(frame, range, out);
    const std::size_t cw = frame.colorWords, runs = out[0], header = out.size();
    out.resize(header + active * finalWords(frame, wanted));
    std::uint32_t* rec = out.data() + header;
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = range.begin + out[1 + 2 * r], length = out[2 + 2 * r];
        for (std::size_t i = start; i < start + length; ++i) {
            for (std::size_t c = 0; c < cw; ++c) *rec++ = frame.color[i * cw + c];
            if (wanted.depth) *rec++ = bitsOf(frame.depth[i]);
            if (wanted.ids) {
                *rec++ = frame.triangleIds[i];
                *rec++ = frame.objectIds[i];
            }
        }
    }
}

namespace {

// f(first pixel index, x, y, n) for each piece of [range) within one row.
template <class F> void forEachRowSpan(PixelRange range, std::size_t width, F&& f)
{
    for (std::size_t i = range.begin; i < range.end;) {
        const std::size_t x = i % width, y = i / width, n = std::min(width - x, range.end - i);
        f(i, x, y, n);
        i += n;
    }
}

// Row y's pixel x of a target plane of T-sized pixel parts.
template <class T> T* rowAt(const PlaneView& plane, std::size_t x, std::size_t y)
{
    return reinterpret_cast<T*>(static_cast<std::byte*>(plane.data) + y * plane.rowBytes) + x;
}

// Records in final order into the target, n pixels of one row from (x, y).
const std::uint32_t* putRecords(const std::uint32_t* rec, std::size_t x, std::size_t y, std::size_t n,
                                std::size_t colorWords, const PlaneRequest& wanted, const RenderTarget& target)
{
    std::uint32_t* color = colorWords ? rowAt<std::uint32_t>(target.color, x * colorWords, y) : nullptr;
    std::uint32_t* depth = wanted.depth ? rowAt<std::uint32_t>(target.depth, x, y) : nullptr;
    std::uint32_t* tri = wanted.ids ? rowAt<std::uint32_t>(target.triangleIds, x, y) : nullptr;
    std::uint32_t* obj = wanted.ids ? rowAt<std::uint32_t>(target.objectIds, x, y) : nullptr;
    for (std::size_t k = 0; k < n; ++k) {
        for (std::size_t c = 0; c < colorWords; ++c) *color++ = *rec++;
        if (depth) *depth++ = *rec++;
        if (tri) {
            *tri++ = *rec++;
            *obj++ = *rec++;
        }
    }
    return rec;
}

} // namespace

void writeFinal(const std::vector<std::uint32_t>& message, PixelRange range, const PlaneRequest& wanted,
                const glm::vec3& background, int width, const RenderTarget& target)
{
    const std::size_t w = std::size_t(width);
    std::uint32_t color[3];
    const std::size_t cw = wanted.color ? backgroundWords(background, wanted.colorFormat, color) : 0;
    // The background everywhere, row by row.
    forEachRowSpan(range, w, [&](std::size_t, std::size_t x, std::size_t y, std::size_t n) {
        if (cw == 1) std::fill_n(rowAt<std::uint32_t>(target.color, x, y), n, color[0]);
        else if (cw == 3) {
            std::uint32_t* p = rowAt<std::uint32_t>(target.color, 3 * x, y);
            for (std::size_t k = 0; k < n; ++k, p += 3) std::copy(color, color + 3, p);
        }
        if (wanted.depth) std::fill_n(rowAt<float>(target.depth, x, y), n, 1.0f);
        if (wanted.ids) {
            std::fill_n(rowAt<std::uint32_t>(target.triangleIds, x, y), n, 0u);
            std::fill_n(rowAt<std::uint32_t>(target.objectIds, x, y), n, 0u);
        }
    });
    // Then the active pixels, run by run.
    const std::size_t words = cw + (wanted.depth ? 1 : 0) + (wanted.ids ? 2 : 0);
    if (message.empty()) throw Error("mpi: an empty final message");
    const std::size_t runs = message[0];
    if (message.size() < 1 + 2 * runs) throw Error("mpi: a final message shorter than its runs");
    const std::uint32_t* rec = message.data() + 1 + 2 * runs;
    const std::uint32_t* const end = message.data() + message.size();
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t start = message[1 + 2 * r], length = message[2 + 2 * r];
        if (start + length > range.size() || std::size_t(end - rec) < length * words)
            throw Error("mpi: a final message's run passes its range or its records");
        const PixelRange run{range.begin + start, range.begin + start + length};
        forEachRowSpan(run, w, [&](std::size_t, std::size_t x, std::size_t y, std::size_t n) {
            rec = putRecords(rec, x, y, n, cw, wanted, target);
        });
    }
}

void copyFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted, const RenderTarget& target)
{
    const std::size_t cw = frame.colorWords;
    forEachRowSpan(range, std::size_t(frame.width), [&](std::size_t i, std::size_t x, std::size_t y, std::size_t n) {
        if (cw) std::memcpy(rowAt<std::uint32_t>(target.color, cw * x, y), &frame.color[cw * i], 4 * cw * n);
        if (wanted.depth) std::memcpy(rowAt<float>(target.depth, x, y), &frame.depth[i], 4 * n);
        if (wanted.ids) {
            std::memcpy(rowAt<std::uint32_t>(target.triangleIds, x, y), &frame.triangleIds[i], 4 * n);
            std::memcpy(rowAt<std::uint32_t>(target.objectIds, x, y), &frame.objectIds[i], 4 * n);
        }
    });
}

} // namespace phongrast::mpi
