// The DTC container ship model (el Moctar et al. 2012; OpenFOAM's DTCHull tutorial) from
// DTC-scaled.stl.gz of the openfoam-examples package, against
// ../shared/validation/dtc-resistance.csv: displaced volume 0.827 m³ and wetted surface
// 6.243 m² at the tutorial's draft T = 0.244 m (its water level z = 0.244 with the keel at
// z = 0), and the free-floating equilibrium for the mass 2 × 412.73 kg (the DTCHullMoving
// tutorial's half-hull mass, doubled) with its centre of mass (2.929541, 0, 0.2).
//   ctest -L validation -R DtcHull --output-on-failure
// Skips when the package is not installed (apt-get install openfoam-examples).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/geometry/GeometryImport.h"
#include "solver/geometry/FloatingEquilibrium.h"

using namespace keelson;

namespace {

const std::filesystem::path kHullFile =
    "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";

struct DtcData {
    double volume = 0.0;
    double wettedSurface = 0.0;
    double draft = 0.0;
    double density = 0.0;
};

// The figures are in the file's comment lines ("T 0.244 m, displacement 0.827 m^3, ...,
// wetted surface 6.243 m^2", "water rho 998.8 kg/m^3").
DtcData readDtcData()
{
    std::ifstream in(std::filesystem::path(KEELSON_SHARED_DIR) / "validation" /
                     "dtc-resistance.csv");
    DtcData d;
    const auto after = [](const std::string& line, const std::string& key) {
        const std::size_t at = line.find(key);
        return at == std::string::npos ? 0.0 : std::stod(line.substr(at + key.size()));
    };
    for (std::string line; std::getline(in, line);) {
        if (line.find("displacement") != std::string::npos) {
            d.draft = after(line, " T ");
            d.volume = after(line, "displacement ");
            d.wettedSurface = after(line, "wetted surface ");
        }
        if (line.find("water rho") != std::string::npos) {
            d.density = after(line, "water rho ");
        }
    }
    return d;
}

}  // namespace

TEST(GeometryImportDtcHull, HydrostaticsAndFreeFloatingEquilibrium)
{
    if (!std::filesystem::exists(kHullFile)) {
        GTEST_SKIP() << kHullFile << " is absent (apt-get install openfoam-examples)";
    }
    const DtcData data = readDtcData();
    ASSERT_GT(data.volume, 0.0) << "could not read ../shared/validation/dtc-resistance.csv";
    EXPECT_DOUBLE_EQ(data.draft, 0.244);
    EXPECT_DOUBLE_EQ(data.density, 998.8);

    const ImportedSurface imported = importGeometry(kHullFile);
    std::cout << imported.report.summary();
    ASSERT_TRUE(imported.report.cleanup.closed);

    HydrostaticHullOptions options;
    options.name = "DTC";
    options.waterDensity = data.density;
    const HydrostaticHull hull(imported.surface, options);
    EXPECT_NEAR(hull.keelHeight(), 0.0, 1e-9);  // keel at z = 0, as the tutorial's setFields
    const HydrostaticProperties h = hull.evaluate({data.draft, 0.0, 0.0});
    std::cout << "[ DTC ] T = " << data.draft << " m: volume " << h.volume << " m^3 (data "
              << data.volume << "), wetted surface " << h.wettedSurface << " m^2 (data "
              << data.wettedSurface << "), A_wp " << h.waterplaneArea << " m^2, LCB "
              << h.centreOfBuoyancy.x() << " m, VCB " << h.centreOfBuoyancy.z() << " m, LCF "
              << h.centreOfFlotation.x() << " m, L_wl " << h.waterlineLength << " m, B_wl "
              << h.waterlineBeam << " m, C_b " << h.blockCoefficient << ", C_m "
              << h.midshipCoefficient << ", C_p " << h.prismaticCoefficient << ", C_wp "
              << h.waterplaneCoefficient << ", BM_T " << h.metacentricRadiusTransverse
              << " m, BM_L " << h.metacentricRadiusLongitudinal << " m\n";
    // The data are given to 3 decimals (±0.06 % and ±0.01 %). The STL holds one closed
    // surface (one component: no separate rudder or propeller, which the tank model
    // carries), facetted with 116,062 triangles. Measured: −0.04 % in volume, +0.03 % in
    // wetted surface; the bound, 0.2 %, is three times the rounding of the volume datum.
    EXPECT_NEAR(h.volume, data.volume, 2e-3 * data.volume);
    EXPECT_NEAR(h.wettedSurface, data.wettedSurface, 2e-3 * data.wettedSurface);

    // Free floating with the tutorial's mass and centre of mass: back at T within 1 mm.
    const Scalar mass = 2.0 * 412.73;
    const FloatingEquilibrium e = findFloatingEquilibrium(hull, mass, Vec3(2.929541, 0.0, 0.2));
    std::cout << "[ DTC ] equilibrium for " << mass << " kg: draft " << e.position.draft
              << " m at x = " << hull.referenceX() << " m, trim "
              << e.position.trim * 180.0 / 3.141592653589793 << " deg, " << e.iterations
              << " Newton iterations\n";
    EXPECT_NEAR(e.position.draft, data.draft, 1e-3);
    EXPECT_NEAR(e.position.trim, 0.0, 1e-3 / 6.0);  // < 1 mm over the hull length
}
