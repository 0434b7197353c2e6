// The hit buffer → the fast path's tiles and spans (fast_geometry.hpp).
// Two passes over the pixels, both in parallel over rows of tiles: the first counts each tile's
// pixels per object and takes their bounds, the second writes them where the counts put them.
// Nothing is appended and nothing is copied afterwards: the lab re-prepares on every camera move.
#include "lightlab/fast/fast_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lightlab/parallel.hpp"

namespace lightlab::fast {

namespace {

/// n / |n|, or false when n has no direction (zero or not finite); the explained path normalises too.
/// Core's hit buffers hold unit normals already: those pass unchanged (normalising would move them by
/// less than 1e-12, far below float's 6e-8), which keeps this pass free of square roots.
bool unitNormal(const Vec3& n, Vec3& unit) {
    const double len2 = glm::dot(n, n);
    if (std::abs(len2 - 1) < 1e-12) {
        unit = n;
        return true;
    }
    if (!(len2 > 0) || !std::isfinite(len2)) {
        // |n|² can overflow (or underflow) for a usable n; let core's careful normalisation decide.
        if (!isFinite(n)) return false;
        const auto u = tryNormalize(n);
        if (!u) return false;
        unit = *u;
        return true;
    }
    unit = n / std::sqrt(len2);
    return true;
}

/// One tile's pixels of one object, as pass 1 finds them.
struct SpanInfo {
    int object = 0;
    std::uint32_t count = 0, runs = 0;
    std::uint32_t lastIndex = 0;  // to see where a run continues
    Point3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    Vec3 nlo{std::numeric_limits<double>::infinity()}, nhi{-std::numeric_limits<double>::infinity()};
};

/// What pass 1 finds in one row of tiles.
struct TileRow {
    std::vector<SpanInfo> spans;  // tile by tile, objects in order of first appearance
    std::vector<int> spansPerTile;
    std::vector<PixelRun> background;
    std::string error;  // the first bad pixel
};

void badPixel(std::string& error, int x, int y, bool positionOk) {
    if (!error.empty()) return;
    error = "fast path: hit buffer pixel (" + std::to_string(x) + ", " + std::to_string(y) +
            "): " + (positionOk ? "the normal has no direction (zero or not finite)" : "the position is not finite");
}

/// The index of `object`'s entry among this tile's spans (they start at `first`), added if new.
std::size_t spanOf(std::vector<SpanInfo>& spans, std::size_t first, int object, std::size_t& cached) {
    if (cached < spans.size() && spans[cached].object == object) return cached;
    for (std::size_t k = first; k < spans.size(); ++k)
        if (spans[k].object == object) return cached = k;
    SpanInfo s;
    s.object = object;
    spans.push_back(s);
    return cached = spans.size() - 1;
}

void countRow(const HitBuffer& hits, int tileSize, int ty, TileRow& row) {
    const int y0 = ty * tileSize, y1 = std::min(hits.height, y0 + tileSize);
    const int tilesX = (hits.width + tileSize - 1) / tileSize;
    for (int y = y0; y < y1; ++y) {
        const std::size_t rowStart = std::size_t(y) * std::size_t(hits.width);
        for (int x = 0; x < hits.width; ++x) {
            if (hits.pixels[rowStart + std::size_t(x)].hit()) continue;
            const auto index = std::uint32_t(rowStart + std::size_t(x));
            if (!row.background.empty() && x > 0 &&
                row.background.back().imageIndex + row.background.back().length == index)
                ++row.background.back().length;
            else
                row.background.push_back({index, 1});
        }
    }
    for (int tx = 0; tx < tilesX; ++tx) {
        const std::size_t first = row.spans.size();
        std::size_t cached = first;
        const int x0 = tx * tileSize, x1 = std::min(hits.width, x0 + tileSize);
        for (int y = y0; y < y1; ++y) {
            for (int x = x0; x < x1; ++x) {
                const auto index = std::uint32_t(std::size_t(y) * std::size_t(hits.width) + std::size_t(x));
                const PixelHit& p = hits.pixels[index];
                if (!p.hit()) continue;
                Vec3 n;
                const bool positionOk = isFinite(p.position);
                if (!positionOk || !unitNormal(p.normal, n)) {
                    badPixel(row.error, x, y, positionOk);
                    continue;
                }
                SpanInfo& s = row.spans[spanOf(row.spans, first, p.object, cached)];
                if (s.count == 0 || s.lastIndex + 1 != index || x == x0) ++s.runs;
                s.lastIndex = index;
                ++s.count;
                s.lo = glm::min(s.lo, p.position);
                s.hi = glm::max(s.hi, p.position);
                s.nlo = glm::min(s.nlo, n);
                s.nhi = glm::max(s.nhi, n);
            }
        }
        row.spansPerTile.push_back(int(row.spans.size() - first));
    }
}

/// Pass 2: the pixels of one row of tiles into their spans (whose offsets pass 1 fixed).
void fillRow(const HitBuffer& hits, int tileSize, int ty, Span* spans, std::vector<PixelRun>& runs, FastGeometry& g,
             const std::vector<int>& spansPerTile) {
    const int y0 = ty * tileSize, y1 = std::min(hits.height, y0 + tileSize);
    for (std::size_t tx = 0; tx < spansPerTile.size(); ++tx) {
        const int count = spansPerTile[tx];
        // Per span of this tile: the next entry and the next run to write.
        std::uint32_t entry[16], run[16];
        std::uint32_t lastIndex[16];
        const int x0 = int(tx) * tileSize, x1 = std::min(hits.width, x0 + tileSize);
        auto fillSpans = [&](int begin, int end) {
            for (int k = begin; k < end; ++k) {
                entry[k - begin] = spans[k].begin;
                run[k - begin] = spans[k].firstRun;
                lastIndex[k - begin] = 0;
            }
            for (int y = y0; y < y1; ++y) {
                for (int x = x0; x < x1; ++x) {
                    const auto index = std::uint32_t(std::size_t(y) * std::size_t(hits.width) + std::size_t(x));
                    const PixelHit& p = hits.pixels[index];
                    if (!p.hit()) continue;
                    int k = begin;
                    while (k < end && spans[k].object != p.object) ++k;
                    if (k == end) continue;  // handled by another group of this tile
                    Span& s = spans[k];
                    const int local = k - begin;
                    Vec3 n(0, 0, 1);
                    unitNormal(p.normal, n);
                    const std::uint32_t e = entry[local]++;
                    const Vec3 rel = p.position - s.origin;
                    g.x[e] = float(rel.x);
                    g.y[e] = float(rel.y);
                    g.z[e] = float(rel.z);
                    g.nx[e] = float(n.x);
                    g.ny[e] = float(n.y);
                    g.nz[e] = float(n.z);
                    if (e == s.begin || lastIndex[local] + 1 != index || x == x0)
                        runs[run[local]++] = {index, 1};
                    else
                        ++runs[run[local] - 1].length;
                    lastIndex[local] = index;
                }
            }
            // Pad to whole SIMD steps with copies of the last pixel (finite, so the padding computes
            // harmless numbers that are never written out).
            for (int k = begin; k < end; ++k) {
                const Span& s = spans[k];
                const std::uint32_t last = s.begin + s.count - 1;
                for (std::uint32_t e = s.begin + s.count; e < s.begin + s.paddedCount; ++e) {
                    g.x[e] = g.x[last];
                    g.y[e] = g.y[last];
                    g.z[e] = g.z[last];
                    g.nx[e] = g.nx[last];
                    g.ny[e] = g.ny[last];
                    g.nz[e] = g.nz[last];
                }
            }
        };
        for (int begin = 0; begin < count; begin += 16) fillSpans(begin, std::min(count, begin + 16));
        spans += count;
    }
}

/// Span::wholeRows for every span (a block of kMaxLanes pixels must never straddle two rows).
void markWholeRowSpans(FastGeometry& g) {
    const int row = g.tileSize;
    if (row < kMaxLanes || (row & (row - 1)) != 0) return;
    for (Span& span : g.spans) {
        bool whole =
            span.count > 0 && span.count == span.paddedCount && span.runCount * std::uint32_t(row) == span.count;
        for (std::uint32_t r = 0; whole && r < span.runCount; ++r) {
            const PixelRun& run = g.runs[span.firstRun + r];
            whole = run.length == std::uint32_t(row) &&
                    (r == 0 || run.imageIndex == g.runs[span.firstRun + r - 1].imageIndex + std::uint32_t(g.width));
        }
        span.wholeRows = whole;
    }
}

}  // namespace

std::size_t FastGeometry::maxSpanPixels() const {
    std::size_t most = 0;
    for (const Span& s : spans) most = std::max<std::size_t>(most, s.paddedCount);
    return most;
}

void prepareGeometry(const HitBuffer& hits, FastGeometry& g, int tileSize) {
    if (tileSize < 1) throw std::invalid_argument("prepareGeometry: tile size must be at least 1");
    if (hits.width < 0 || hits.height < 0 || hits.pixels.size() != std::size_t(hits.width) * std::size_t(hits.height))
        throw std::invalid_argument("prepareGeometry: the hit buffer has " + std::to_string(hits.pixels.size()) +
                                    " pixels, not width x height = " + std::to_string(hits.width) + " x " +
                                    std::to_string(hits.height));
    g.width = hits.width;
    g.height = hits.height;
    g.tileSize = tileSize;
    g.coveredPixels = 0;
    const int tilesY = (hits.height + tileSize - 1) / tileSize;
    std::vector<TileRow> rows(std::size_t(std::max(tilesY, 0)));
    parallelFor(rows.size(), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t ty = begin; ty < end; ++ty) countRow(hits, tileSize, int(ty), rows[ty]);
    });

    // Offsets: each span starts on a whole SIMD step.
    g.spans.clear();
    g.backgroundRuns.clear();
    std::size_t floats = 0, runs = 0;
    std::vector<std::size_t> firstSpanOfRow;
    for (const TileRow& row : rows) {
        if (!row.error.empty()) throw std::invalid_argument(row.error);
        firstSpanOfRow.push_back(g.spans.size());
        for (const SpanInfo& info : row.spans) {
            Span s;
            s.object = info.object;
            s.begin = std::uint32_t(floats);
            s.count = info.count;
            s.paddedCount = (info.count + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
            s.firstRun = std::uint32_t(runs);
            s.runCount = info.runs;
            s.boundsMin = info.lo;
            s.boundsMax = info.hi;
            s.normalMin = info.nlo;
            s.normalMax = info.nhi;
            s.origin = (info.lo + info.hi) * 0.5;  // positions are stored relative to the centre
            floats += s.paddedCount;
            runs += s.runCount;
            g.coveredPixels += s.count;
            g.spans.push_back(s);
        }
        g.backgroundRuns.insert(g.backgroundRuns.end(), row.background.begin(), row.background.end());
    }
    for (AlignedFloats* a : {&g.x, &g.y, &g.z, &g.nx, &g.ny, &g.nz}) a->resize(floats);
    g.runs.resize(runs);
    parallelFor(rows.size(), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t ty = begin; ty < end; ++ty)
            fillRow(hits, tileSize, int(ty), g.spans.data() + firstSpanOfRow[ty], g.runs, g, rows[ty].spansPerTile);
    });
    markWholeRowSpans(g);
}

FastGeometry prepareGeometry(const HitBuffer& hits, int tileSize) {
    FastGeometry g;
    prepareGeometry(hits, g, tileSize);
    return g;
}

}  // namespace lightlab::fast
