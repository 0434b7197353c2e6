// fuzz_ies's property: any bytes as an IES LM-63 file, then the goniometric table made from it
// (fuzz_checks.hpp).
#include <cmath>
#include <string>
#include <string_view>

#include "byte_reader.hpp"
#include "fuzz_checks.hpp"
#include "lightlab/lights/goniometric_table.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"

namespace fuzzcheck {

using namespace lightlab;

namespace {

const char* kFileName = "fuzz.ies";

[[noreturn]] void fail(const std::string& what) { throw Violation(what); }

void requireAscending(const std::vector<double>& axis, double lo, double hi, const char* name) {
    if (axis.empty()) fail(std::string("table has no ") + name + " angles");
    for (std::size_t i = 0; i < axis.size(); ++i) {
        if (!std::isfinite(axis[i]) || axis[i] < lo || axis[i] > hi)
            fail(std::string("table ") + name + " angle out of range");
        if (i > 0 && !(axis[i] > axis[i - 1])) fail(std::string("table ") + name + " angles do not ascend");
    }
}

/// The table's promises (goniometric_table.hpp) and that reading it never gives NaN or a negative intensity.
void checkTable(const GoniometricTable& table, ByteReader& angles) {
    // Type C: θ in [0, 180], φ in [0, 360]; types A and B: V in [−90, 90], H in [−180, 180] (goniometric_table.hpp).
    const bool typeC = table.system == PhotometricSystem::TypeC;
    requireAscending(table.thetaDeg, typeC ? 0 : -90, typeC ? 180 : 90, "theta");
    requireAscending(table.phiDeg, typeC ? 0 : -180, typeC ? 360 : 180, "phi");
    if (table.values.size() != table.thetaDeg.size() * table.phiDeg.size()) fail("table values do not fill the grid");
    for (double v : table.values)
        if (!std::isfinite(v) || v < 0) fail("table value negative or not finite");
    auto probe = [&](double theta, double phi) {
        const double v = table.sample(theta, phi);
        if (!std::isfinite(v) || v < 0)
            fail("sample(" + std::to_string(theta) + ", " + std::to_string(phi) + ") = " + std::to_string(v));
        if (!table.contains(theta, phi) && v != 0) fail("sample outside the table's angles is not 0");
    };
    // A fixed grid over the whole sphere, the edges exactly, and a few angles from the input (any float).
    for (double theta = 0; theta <= 180; theta += 15)
        for (double phi = 0; phi <= 360; phi += 30) probe(theta, phi);
    for (double theta : {table.thetaDeg.front(), table.thetaDeg.back()})
        for (double phi : {table.phiDeg.front(), table.phiDeg.back(), -1e-300, 360.0 + 1e-9, -720.0, 1e300})
            probe(theta, phi);
    for (int k = 0; k < 8 && !angles.empty(); ++k) {
        const float theta = angles.anyFloat(), phi = angles.anyFloat();
        if (std::isfinite(theta) && std::isfinite(phi)) probe(theta, phi);
    }
    // The flux in closed form (bilinear; Catmull-Rom's quadrature would make each input 100× slower).
    if (table.interpolation == TableInterpolation::Bilinear) {
        const double flux = luminousFlux(table);
        if (!std::isfinite(flux) || flux < 0) fail("luminous flux " + std::to_string(flux));
    }
}

}  // namespace

void checkIesText(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    IesFile file;
    try {
        file = parseIes(bytes, kFileName);
    } catch (const std::exception& e) {
        requireClearInputError(e, kFileName);
        return;
    }
    if (!std::isfinite(file.candelaScale())) fail("candela scale not finite");
    for (double c : file.candela)
        if (!std::isfinite(c)) fail("a candela value is not finite");
    // The last bytes double as probe angles (the file's own text, read as floats: arbitrary values).
    ByteReader angles(data + size - std::min<std::size_t>(size, 64), std::min<std::size_t>(size, 64));
    for (TableInterpolation interpolation :
         {TableInterpolation::Bilinear, TableInterpolation::Nearest, TableInterpolation::CatmullRom}) {
        GoniometricTable table;
        try {
            table = goniometricTableFromIes(file, 0, interpolation);
        } catch (const std::exception& e) {
            requireClearInputError(e, kFileName);
            return;
        }
        checkTable(table, angles);
    }
}

}  // namespace fuzzcheck
