// The ParaView files: one point per grain with its arrays, one line per intact bond with its
// stress ratios, broken bonds dropped, and a .pvd series listing the files by time.
#include "TestHelpers.H"
#include "VtkWriter.H"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <unistd.h>

using namespace dem;
using namespace dem::test;

namespace
{
std::string slurp(const std::string& path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string tempPath(const std::string& name)
{
    return ::testing::TempDir() + std::to_string(::getpid()) + "-" + name;
}

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    {
        ++n;
    }
    return n;
}
} // namespace

TEST(Vtk, GrainsBondsAndSeries)
{
    EngineSettings<2> s;
    s.gravity.setZero();
    Simulation<2> sim(box<2>(20 * diameter, 20 * diameter), ContactParameters{}, s);
    for (int k = 0; k < 3; ++k)
    {
        sim.addGrain(vec<2>((5 + k) * diameter, 10 * diameter), radius, density, Group::crust);
    }
    sim.addBond(0, 1, 0.5 * radius, 4.5e4, 4.5e4);
    sim.addBond(1, 2, 0.5 * radius, 4.5e4, 4.5e4);
    // Load bond 0 in tension to half its strength.
    sim.bonds()[0].normalForce = -0.5 * 4.5e4 * bond::area(0.5 * radius);

    const std::string grains = tempPath("grains.vtp"), bonds = tempPath("bonds.vtp");
    sim.particles().exposure = {1.0, 0.0, 0.5};
    sim.particles().entrained = {0, 1, 0};
    writeGrainsVtp(grains, sim);
    writeBondsVtp(bonds, sim);
    const std::string g = slurp(grains), b = slurp(bonds);
    EXPECT_NE(g.find("NumberOfPoints=\"3\""), std::string::npos);
    for (const char* array :
         {"radius", "velocity", "angularVelocity", "group", "exposed", "entrained", "id", "rank"})
    {
        EXPECT_NE(g.find("Name=\"" + std::string(array) + "\""), std::string::npos) << array;
    }
    EXPECT_NE(b.find("NumberOfLines=\"2\""), std::string::npos) << b;
    EXPECT_NE(b.find("Name=\"sigmaRatio\""), std::string::npos);
    EXPECT_NE(b.find("Name=\"tauRatio\""), std::string::npos);
    // sigma/sigma_c of the loaded bond is 0.5, of the other 0.
    const auto sigma = b.find("Name=\"sigmaRatio\" format=\"ascii\">\n");
    ASSERT_NE(sigma, std::string::npos);
    std::istringstream values(b.substr(b.find('\n', sigma) + 1));
    double first = -1, second = -1;
    values >> first >> second;
    EXPECT_NEAR(first, 0.5, 1e-9);
    EXPECT_NEAR(second, 0.0, 1e-12);

    // A broken bond leaves the file.
    sim.bonds()[1].broken = true;
    writeBondsVtp(bonds, sim);
    EXPECT_NE(slurp(bonds).find("NumberOfLines=\"1\""), std::string::npos);

    PvdSeries series(tempPath("grains.pvd"));
    series.add(0.0, "grains_0.vtp");
    series.add(0.02, "grains_1.vtp");
    const std::string pvd = slurp(tempPath("grains.pvd"));
    EXPECT_EQ(count(pvd, "<DataSet "), 2u);
    EXPECT_NE(pvd.find("timestep=\"0.02\" part=\"0\" file=\"grains_1.vtp\""), std::string::npos);
}
