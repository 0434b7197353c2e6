#pragma once
/// \file fast_geometry.hpp
/// The hit buffer as the fast path reads it: only the covered pixels (background pixels are never
/// shaded), as float structure of arrays, cut into tiles and within a tile grouped by object so
/// that one SIMD step always shades one material. Made once per camera and geometry; re-shading
/// (a light moved, a slider changed) reuses it.
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "lightlab/fast/simd_targets.hpp"
#include "lightlab/hit_buffer.hpp"

namespace lightlab::fast {

/// std::allocator with 64-byte alignment: a SIMD load of a span's data never straddles a cache line.
template <class T> struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t kAlignment{64};
    CacheLineAllocator() = default;
    template <class U> CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
    template <class U> bool operator==(const CacheLineAllocator<U>&) const { return true; }
};
using AlignedFloats = std::vector<float, CacheLineAllocator<float>>;

/// Consecutive covered pixels of one image row that belong to one span (output is copied run by run).
struct PixelRun {
    std::uint32_t imageIndex;  ///< first pixel, row-major index into the image
    std::uint32_t length;
};

/// The covered pixels of one object inside one tile.
struct Span {
    int object = 0;                 ///< index into Scene::objects
    std::uint32_t begin = 0;        ///< first entry in the SoA arrays (a multiple of kMaxLanes)
    std::uint32_t count = 0;        ///< covered pixels
    std::uint32_t paddedCount = 0;  ///< count rounded up to a multiple of kMaxLanes (padding repeats the last pixel)
    std::uint32_t firstRun = 0, runCount = 0;
    Point3 origin{0, 0, 0};  ///< positions are stored relative to it (float keeps the digits that matter)
    Point3 boundsMin{0, 0, 0}, boundsMax{0, 0, 0};  ///< of the hit positions (double, absolute)
    Vec3 normalMin{0, 0, 0}, normalMax{0, 0, 0};    ///< component-wise bounds of the unit normals
    /// Its runs are whole rows of the tile, one image row below the other (a tile inside an object),
    /// and the tile size is a power of two ≥ kMaxLanes: the kernel can write its RGBA into the image.
    bool wholeRows = false;
};

struct FastGeometry {
    int width = 0, height = 0;
    std::size_t coveredPixels = 0;
    int tileSize = 32;
    /// x − origin and n per entry, float. Entry k of a span is the k-th covered pixel of its runs.
    AlignedFloats x, y, z, nx, ny, nz;
    std::vector<Span> spans;
    std::vector<PixelRun> runs;
    std::vector<PixelRun> backgroundRuns;  ///< the pixels no object covers (written, never shaded)
    std::size_t maxSpanPixels() const;
};

/// Build the fast path's view of a hit buffer (all cores). Throws std::invalid_argument naming the
/// pixel when a covered pixel has a normal without a direction (zero, NaN) or a position that is
/// not finite, like the explained path does.
FastGeometry prepareGeometry(const HitBuffer&, int tileSize = 32);
/// The same into an existing FastGeometry, reusing its memory (no page faults for a new camera).
void prepareGeometry(const HitBuffer&, FastGeometry& into, int tileSize = 32);

}  // namespace lightlab::fast
