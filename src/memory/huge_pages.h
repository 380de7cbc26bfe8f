// Storage for the frame's big arrays (set-up records, transformed vertices):
// on 2 MB pages where the kernel gives them (Linux transparent huge pages,
// asked for with madvise; elsewhere, or when refused, ordinary pages), and
// grown without value-initialising. A million-triangle frame's set-up
// records fill ~130 MB: on 4 KB pages their first frame takes ~32 000 page
// faults (touching 128 MB took ~400 ms on the VM this was measured on, ~12 ms
// on huge pages), and resize() would first zero every byte that set-up then
// overwrites.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace phongrast {

// At least `bytes` bytes aligned to 64, on huge pages when bytes is at least
// one huge page. Free with std::free. Throws std::bad_alloc.
void* allocateHugePages(std::size_t bytes);

// Asks for huge pages under [p, p + bytes) before it is first touched (the
// whole 2 MB pages inside it; nothing for a smaller range). For storage we
// do not allocate ourselves, such as the public Framebuffer's vectors.
void adviseHugePages(void* p, std::size_t bytes);

// v.resize(n), its old contents dropped rather than copied when it must grow
// (they are rewritten), and new storage advised first: reserve (allocates
// without touching), advise, then resize (any fill faults it in). A
// FrameVector is on huge pages already: for it, this only saves the copy.
template<class Vector> void resizeOnHugePages(Vector& v, std::size_t n)
{
    if (n > v.capacity()) {
        Vector().swap(v); // the old contents are not kept (they are rewritten)
        v.reserve(n);
        adviseHugePages(v.data(), n * sizeof(typename Vector::value_type));
    }
    v.resize(n);
}

template<class T> struct FrameAllocator {
    using value_type = T;
    FrameAllocator() = default;
    template<class U> FrameAllocator(const FrameAllocator<U>&) noexcept {}

    T* allocate(std::size_t n)
    {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(allocateHugePages(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { std::free(p); }

    // resize() default-initialises: nothing is written for trivial types.
    template<class U> void construct(U* p) noexcept(noexcept(U())) { ::new (static_cast<void*>(p)) U; }
    template<class U, class... Args> void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template<class U> bool operator==(const FrameAllocator<U>&) const noexcept { return true; }
    template<class U> bool operator!=(const FrameAllocator<U>&) const noexcept { return false; }
};

template<class T> using FrameVector = std::vector<T, FrameAllocator<T>>;

} // namespace phongrast
