// The hit buffer → the fast path's tiles and spans (fast_geometry.hpp).
#include "lightlab/fast/fast_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lightlab/parallel.hpp"

namespace lightlab::fast {

namespace {

/// One tile row's share, built in parallel and appended in order afterwards.
struct RowPart {
    AlignedFloats x, y, z, nx, ny, nz;
    std::vector<Span> spans;   // begin/firstRun relative to this part
    std::vector<PixelRun> runs;
    std::string error;         // the first bad pixel, if any
};

void checkPixel(const PixelHit& p, int px, int py, std::string& error) {
    if (!error.empty()) return;
    const bool finitePosition = isFinite(p.position);
    const bool usableNormal = isFinite(p.normal) && glm::dot(p.normal, p.normal) > 0;
    if (finitePosition && usableNormal) return;
    error = "fast path: hit buffer pixel (" + std::to_string(px) + ", " + std::to_string(py) + "): " +
            (finitePosition ? "the normal has no direction (zero or not finite)" : "the position is not finite");
}

void appendSpan(const HitBuffer& hits, int tileX0, int tileY0, int tileX1, int tileY1, int object, RowPart& part) {
    Span span;
    span.object = object;
    // Bounds first: the origin (their centre) must be known before positions are stored relative to it.
    Point3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    Vec3 nlo(std::numeric_limits<double>::infinity()), nhi(-std::numeric_limits<double>::infinity());
    for (int y = tileY0; y < tileY1; ++y) {
        for (int x = tileX0; x < tileX1; ++x) {
            const PixelHit& p = hits.at(x, y);
            if (p.object != object) continue;
            checkPixel(p, x, y, part.error);
            const Vec3 n = normalizeOr(p.normal, Vec3(0, 0, 1));
            lo = glm::min(lo, p.position);
            hi = glm::max(hi, p.position);
            nlo = glm::min(nlo, n);
            nhi = glm::max(nhi, n);
        }
    }
    span.boundsMin = lo;
    span.boundsMax = hi;
    span.normalMin = nlo;
    span.normalMax = nhi;
    span.origin = (lo + hi) * 0.5;
    if (!isFinite(span.origin)) span.origin = Point3(0);

    span.begin = std::uint32_t(part.x.size());
    span.firstRun = std::uint32_t(part.runs.size());
    for (int y = tileY0; y < tileY1; ++y) {
        for (int x = tileX0; x < tileX1; ++x) {
            const PixelHit& p = hits.at(x, y);
            if (p.object != object) continue;
            const std::uint32_t index = std::uint32_t(y) * std::uint32_t(hits.width) + std::uint32_t(x);
            if (span.runCount > 0 && part.runs.back().imageIndex + part.runs.back().length == index &&
                x != tileX0) {
                ++part.runs.back().length;
            } else {
                part.runs.push_back({index, 1});
                ++span.runCount;
            }
            const Vec3 rel = p.position - span.origin;
            const Vec3 n = normalizeOr(p.normal, Vec3(0, 0, 1));
            part.x.push_back(float(rel.x));
            part.y.push_back(float(rel.y));
            part.z.push_back(float(rel.z));
            part.nx.push_back(float(n.x));
            part.ny.push_back(float(n.y));
            part.nz.push_back(float(n.z));
            ++span.count;
        }
    }
    // Pad to whole SIMD steps with copies of the last pixel (finite, so the padding computes
    // harmless numbers that are never written out).
    span.paddedCount = (span.count + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
    for (std::uint32_t k = span.count; k < span.paddedCount; ++k) {
        for (AlignedFloats* a : {&part.x, &part.y, &part.z, &part.nx, &part.ny, &part.nz}) a->push_back(a->back());
    }
    part.spans.push_back(span);
}

}  // namespace

std::size_t FastGeometry::maxSpanPixels() const {
    std::size_t most = 0;
    for (const Span& s : spans) most = std::max<std::size_t>(most, s.paddedCount);
    return most;
}

FastGeometry prepareGeometry(const HitBuffer& hits, int tileSize) {
    if (tileSize < 1) throw std::invalid_argument("prepareGeometry: tile size must be at least 1");
    if (hits.pixels.size() != std::size_t(hits.width) * std::size_t(hits.height))
        throw std::invalid_argument("prepareGeometry: the hit buffer has " + std::to_string(hits.pixels.size()) +
                                    " pixels, not width x height = " + std::to_string(hits.width) + " x " +
                                    std::to_string(hits.height));
    FastGeometry g;
    g.width = hits.width;
    g.height = hits.height;
    g.tileSize = tileSize;
    const int tilesX = (hits.width + tileSize - 1) / tileSize;
    const int tilesY = (hits.height + tileSize - 1) / tileSize;
    std::vector<RowPart> parts(std::size_t(std::max(tilesY, 0)));

    parallelFor(parts.size(), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t ty = begin; ty < end; ++ty) {
            RowPart& part = parts[ty];
            const int y0 = int(ty) * tileSize, y1 = std::min(hits.height, y0 + tileSize);
            for (int tx = 0; tx < tilesX; ++tx) {
                const int x0 = tx * tileSize, x1 = std::min(hits.width, x0 + tileSize);
                // The objects present in this tile, in order of first appearance.
                std::vector<int> objects;
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x) {
                        const int o = hits.at(x, y).object;
                        if (o >= 0 && std::find(objects.begin(), objects.end(), o) == objects.end()) objects.push_back(o);
                    }
                for (int o : objects) appendSpan(hits, x0, y0, x1, y1, o, part);
            }
        }
    });

    std::size_t floats = 0, spans = 0, runs = 0;
    for (const RowPart& p : parts) {
        if (!p.error.empty()) throw std::invalid_argument(p.error);
        floats += p.x.size();
        spans += p.spans.size();
        runs += p.runs.size();
    }
    for (AlignedFloats* a : {&g.x, &g.y, &g.z, &g.nx, &g.ny, &g.nz}) a->reserve(floats);
    g.spans.reserve(spans);
    g.runs.reserve(runs);
    for (const RowPart& p : parts) {
        const auto floatOffset = std::uint32_t(g.x.size()), runOffset = std::uint32_t(g.runs.size());
        g.x.insert(g.x.end(), p.x.begin(), p.x.end());
        g.y.insert(g.y.end(), p.y.begin(), p.y.end());
        g.z.insert(g.z.end(), p.z.begin(), p.z.end());
        g.nx.insert(g.nx.end(), p.nx.begin(), p.nx.end());
        g.ny.insert(g.ny.end(), p.ny.begin(), p.ny.end());
        g.nz.insert(g.nz.end(), p.nz.begin(), p.nz.end());
        g.runs.insert(g.runs.end(), p.runs.begin(), p.runs.end());
        for (Span s : p.spans) {
            s.begin += floatOffset;
            s.firstRun += runOffset;
            g.coveredPixels += s.count;
            g.spans.push_back(s);
        }
    }
    // Runs of background pixels, so that a frame can write the background without touching the rest.
    for (int y = 0; y < hits.height; ++y) {
        for (int x = 0; x < hits.width; ++x) {
            if (hits.at(x, y).hit()) continue;
            const std::uint32_t index = std::uint32_t(y) * std::uint32_t(hits.width) + std::uint32_t(x);
            if (!g.backgroundRuns.empty() && x > 0 &&
                g.backgroundRuns.back().imageIndex + g.backgroundRuns.back().length == index)
                ++g.backgroundRuns.back().length;
            else
                g.backgroundRuns.push_back({index, 1});
        }
    }
    return g;
}

}  // namespace lightlab::fast
