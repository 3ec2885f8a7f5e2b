// compareBeds: how far apart two states of the same bed are (bed files: constant/bed.dat or a
// run's restart/state.dat), grain by grain matched by id. Used to check that a run on N ranks
// follows the serial one (docs/parallel.md) and that a restart repeats a run.
//
// usage: compareBeds A B
// Prints one line of key=value pairs:
//   grains=<n> time=<s> steps=<n> position=<max |x_A - x_B| in diameters> velocity=<max |v_A - v_B|
//   in m/s> spin=<max |w_A - w_B| in rad/s> bondsA=<intact> bondsB=<intact> brokenA=<n> brokenB=<n>
// Exit status 0 when both hold the same grains (ids) in the same box at the same step, 1 if not,
// 2 for a file that cannot be read.
#include "BedFile.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <unordered_map>

namespace
{

template <int D> int compare(const std::string& pathA, const std::string& pathB)
{
    const dem::ContactParameters contact;
    const dem::Simulation<D> a = dem::readBed<D>(pathA, contact, dem::EngineSettings<D>{});
    const dem::Simulation<D> b = dem::readBed<D>(pathB, contact, dem::EngineSettings<D>{});
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    if (pa.size() != pb.size() || a.steps() != b.steps() ||
        (a.box().length - b.box().length).norm() > 1e-12 * a.box().length.norm())
    {
        std::cerr << "compareBeds: the states differ in grains (" << pa.size() << ", " << pb.size()
                  << "), steps (" << a.steps() << ", " << b.steps() << ") or box\n";
        return 1;
    }
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < pb.size(); ++i)
    {
        index[pb.id[i]] = i;
    }
    double position = 0.0, velocity = 0.0, spin = 0.0, diameter = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        const auto it = index.find(pa.id[i]);
        if (it == index.end())
        {
            std::cerr << "compareBeds: grain " << pa.id[i] << " of " << pathA << " is not in "
                      << pathB << "\n";
            return 1;
        }
        const std::size_t j = it->second;
        // Periodic along x (and z): the nearest image.
        dem::Vec<D> dx = pa.position[i] - pb.position[j];
        for (int axis = 0; axis < D; ++axis)
        {
            if (axis != dem::verticalAxis)
            {
                const double l = a.box().length[axis];
                dx[axis] -= l * std::round(dx[axis] / l);
            }
        }
        position = std::max(position, dx.norm());
        velocity = std::max(velocity, (pa.velocity[i] - pb.velocity[j]).norm());
        if constexpr (D == 2)
        {
            spin = std::max(spin, std::abs(pa.angularVelocity[i] - pb.angularVelocity[j]));
        }
        else
        {
            spin = std::max(spin, (pa.angularVelocity[i] - pb.angularVelocity[j]).norm());
        }
        diameter += 2.0 * pa.radius[i] / pa.size();
    }
    std::cout.precision(3);
    std::cout << "grains=" << pa.size() << " time=" << a.time() << " steps=" << a.steps()
              << " position=" << position / diameter << " velocity=" << velocity << " spin=" << spin
              << " bondsA=" << a.intactBonds() << " bondsB=" << b.intactBonds()
              << " brokenA=" << a.bondsBroken() << " brokenB=" << b.bondsBroken() << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: compareBeds A B   (two bed files of the same bed)\n";
        return 2;
    }
    try
    {
        const dem::BedFileInfo info = dem::readBedInfo(argv[1]);
        if (dem::readBedInfo(argv[2]).dimension != info.dimension)
        {
            std::cerr << "compareBeds: one state is 2D, the other 3D\n";
            return 1;
        }
        return info.dimension == 2 ? compare<2>(argv[1], argv[2]) : compare<3>(argv[1], argv[2]);
    }
    catch (const std::exception& e)
    {
        std::cerr << "compareBeds: " << e.what() << "\n";
        return 2;
    }
}
