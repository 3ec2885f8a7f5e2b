// Settle benchmark driver: reads grains from a text file (written by utilities/bench/settle),
// lets them fall onto the bottom wall for a fixed number of steps and prints the throughput in
// particle-steps per second together with physics figures to compare with the peer code.
// For the calm-bed workload it also makes the bed (--make-bed: the paper's procedure, libdem's
// BedBuilder) and runs it under the log-law wind on its exposed grains, with or without sleeping
// grains (--wind, --sleeping).
#include "Bed.H"
#include "Entrainment.H"
#include "Exposure.H"
#include "Simulation.H"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>

namespace
{

void usage()
{
    std::cerr << "usage: demSettle --input FILE --steps N --dt DT [--kn KN] [--kt KT]\n"
                 "                 [--damping BETA] [--friction MU] [--skin SKIN]\n"
                 "                 [--warmup W] [--windows R] [--sleeping 0|1]\n"
                 "                 [--shuffle SEED] [--sort-interval N]\n"
                 "                 [--wind USTAR --zero-plane Y0\n"
                 "                  --roughness Z0 [--exposure-interval N]]\n"
                 "       demSettle --make-bed FILE --dim 2|3 --length L --grains N [--seed S]\n"
                 "                 [--stiffness-scale S] [--zero-plane-depth P]\n"
                 "FILE: '# dim Lx Ly Lz' comment, 'dim Lx Ly Lz', 'N', then N lines "
                 "'x y z diameter density'\n"
                 "--make-bed writes FILE and FILE.exposed (the 1-based numbers of the grains that "
                 "are exposed to the wind)\n";
}

struct Options
{
    std::string input, makeBed;
    long steps = 0, warmup = 0, windows = 1;
    double dt = 0.0, kn = 2e6, kt = 2e6, damping = 0.2, friction = 0.3, skin = 0.0;
    bool sleeping = false;
    long shuffle = 0;     // the grains added in a random order (this seed); 0: in the file's
    int sortInterval = 0; // EngineSettings::sortInterval: spatial sort every N list rebuilds
    double uStar = 0.0, zeroPlane = 0.0, roughness = 0.0; // [m/s], [m], [m]; uStar 0: no wind
    int exposureInterval = 10;
    // --make-bed
    int dim = 2;
    double length = 80.0, stiffnessScale = 1e-3, zeroPlaneDepth = 1.0;
    long grains = 2000, seed = 1;
};

Options parse(int argc, char** argv)
{
    Options o;
    std::map<std::string, std::string> kv;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        kv[argv[a]] = argv[a + 1];
    }
    const bool makeBed = kv.count("--make-bed") > 0;
    if (argc % 2 == 0 ||
        (!makeBed && (!kv.count("--input") || !kv.count("--steps") || !kv.count("--dt"))))
    {
        usage();
        std::exit(2);
    }
    auto num = [&](const char* key, double& v)
    {
        if (kv.count(key))
        {
            v = std::stod(kv[key]);
        }
    };
    auto whole = [&](const char* key, long& v)
    {
        if (kv.count(key))
        {
            v = std::stol(kv[key]);
        }
    };
    if (makeBed)
    {
        o.makeBed = kv["--make-bed"];
        long dim = 2;
        whole("--dim", dim);
        o.dim = static_cast<int>(dim);
        num("--length", o.length);
        whole("--grains", o.grains);
        whole("--seed", o.seed);
        num("--stiffness-scale", o.stiffnessScale);
        num("--zero-plane-depth", o.zeroPlaneDepth);
        return o;
    }
    o.input = kv["--input"];
    o.steps = std::stol(kv["--steps"]);
    o.dt = std::stod(kv["--dt"]);
    whole("--warmup", o.warmup);
    whole("--windows", o.windows);
    o.sleeping = kv.count("--sleeping") && kv["--sleeping"] != "0";
    whole("--shuffle", o.shuffle);
    long sortInterval = 0;
    whole("--sort-interval", sortInterval);
    o.sortInterval = static_cast<int>(sortInterval);
    num("--wind", o.uStar);
    num("--zero-plane", o.zeroPlane);
    num("--roughness", o.roughness);
    long interval = o.exposureInterval;
    whole("--exposure-interval", interval);
    o.exposureInterval = static_cast<int>(interval);
    num("--kn", o.kn);
    num("--kt", o.kt);
    num("--damping", o.damping);
    num("--friction", o.friction);
    num("--skin", o.skin);
    return o;
}

std::istringstream dataLines(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
    {
        std::cerr << "demSettle: cannot open " << path << "\n";
        std::exit(1);
    }
    std::ostringstream body;
    for (std::string line; std::getline(in, line);)
    {
        if (!line.empty() && line[0] != '#')
        {
            body << line << '\n';
        }
    }
    return std::istringstream(body.str());
}

template <int D> int run(const Options& o, std::istringstream& in, const double length[3])
{
    dem::ContactParameters c;
    c.normalStiffness = o.kn;
    c.tangentialStiffness = o.kt;
    c.normalDampingRatio = c.tangentialDampingRatio = o.damping;
    c.friction = o.friction;
    dem::Box<D> box;
    for (int a = 0; a < D; ++a)
    {
        box.length[a] = length[a];
    }
    dem::EngineSettings<D> settings;
    settings.skin = o.skin;
    settings.sortInterval = o.sortInterval; // (the wind's exposures are the grains' own fields)
    dem::Simulation<D> sim(box, c, settings);
    long n = 0;
    in >> n;
    std::vector<std::array<double, 5>> grains(static_cast<std::size_t>(std::max(n, 0L)));
    for (long i = 0; i < n; ++i)
    {
        double x[3], d, rho;
        in >> x[0] >> x[1] >> x[2] >> d >> rho;
        if (!in)
        {
            std::cerr << "demSettle: " << o.input << " ends after " << i << " of " << n
                      << " grains\n";
            return 1;
        }
        grains[i] = {x[0], x[1], x[2], d, rho};
    }
    if (o.shuffle > 0) // memory order unrelated to space: what a bed of grains placed at random has
    {
        std::mt19937_64 random(static_cast<std::uint64_t>(o.shuffle));
        std::shuffle(grains.begin(), grains.end(), random);
    }
    for (const auto& g : grains)
    {
        dem::Vec<D> pos;
        for (int a = 0; a < D; ++a)
        {
            pos[a] = g[a];
        }
        sim.addGrain(pos, 0.5 * g[3], g[4]);
    }
    sim.setTimeStep(o.dt);
    if (o.sleeping)
    {
        dem::SleepSettings sleeping; // the defaults of the case dictionaries
        sleeping.enabled = true;
        sim.setSleeping(sleeping);
    }
    // The log-law wind on the exposed grains, as entrainFoam applies it (exposure columns a tenth
    // of the smallest diameter).
    double smallest = 1e300;
    for (double r : sim.particles().radius)
    {
        smallest = std::min(smallest, 2.0 * r);
    }
    dem::WindDrag<D> drag(
        dem::LogLawWind{o.uStar, 0.4, o.roughness > 0 ? o.roughness : 1.0, o.zeroPlane},
        dem::FluidProperties{}, 0.1 * smallest, o.exposureInterval, box);
    if (o.uStar > 0.0)
    {
        sim.addForceHook([&](dem::Simulation<D>& s) { drag.apply(s); });
    }
    sim.step(); // first list build and forces outside the timing
    sim.run(o.warmup);
    const long asleepBefore = static_cast<long>(sim.sleepingGrains());
    // R timed windows of S steps each after the warm-up; the last line gives the median.
    std::vector<double> walls;
    for (long w = 0; w < std::max(1L, o.windows); ++w)
    {
        const auto start = std::chrono::steady_clock::now();
        sim.run(o.steps);
        walls.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "window=" << w + 1 << " asleep=" << double(sim.sleepingGrains()) / n
                  << " windowRate=" << n * o.steps / walls.back() << "\n";
    }
    std::vector<double> sorted = walls;
    std::sort(sorted.begin(), sorted.end());
    const double wall = sorted[sorted.size() / 2];
    double meanHeight = 0.0, highestBottom = -1e300;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        meanHeight += p.position[i][dem::verticalAxis] / n;
        highestBottom = std::max(highestBottom, p.position[i][dem::verticalAxis] - p.radius[i]);
    }
    std::cout << "grains=" << n << " steps=" << o.steps << " warmup=" << o.warmup << " dt=" << o.dt
              << " listBuilds=" << sim.neighbours().builds() << " contacts=" << sim.contacts()
              << " renumberings=" << sim.renumberings()
              << " nearPairBuilds=" << sim.nearPairBuilds() << " nearPairs=" << sim.nearPairs()
              << " listedPairs=" << sim.neighbours().pairs() << "\n";
    std::cout << "meanHeight=" << meanHeight << " kineticEnergy=" << sim.energy().kinetic()
              << " maxSpeed=" << sim.maxSpeed() << " highestBottom=" << highestBottom << "\n";
    if (o.uStar > 0.0)
    {
        std::cout << "uStar=" << o.uStar << " dragX=" << drag.totalForce(sim)[0] << "\n";
    }
    if (o.sleeping)
    {
        std::cout << "asleepAtStart=" << double(asleepBefore) / n
                  << " asleepAtEnd=" << double(sim.sleepingGrains()) / n
                  << " fellAsleep=" << sim.fallsAsleep() << " wokeUp=" << sim.wakeUps() << "\n";
    }
    // One window: its wall time; several: the median window's.
    std::cout << "wallTime=" << wall << " particleStepsPerSecond=" << n * o.steps / wall << "\n";
    return 0;
}

// The calm bed: the paper's procedure (sandBed's recipe by default: 80 d, 2000 grains placed,
// cut at 12 d, settled at stiffness scale 1e-3), written for demSettle and the peers.
template <int D> int makeBed(const Options& o)
{
    dem::BedParameters b;
    b.length = o.length;
    b.grains = o.grains;
    b.seed = static_cast<std::uint64_t>(o.seed);
    const dem::GrainParameters g;
    const dem::Simulation<D> sim =
        dem::BedBuilder<D>(g, b, dem::ContactParameters{}, o.stiffnessScale).create();
    const dem::BedSummary summary = dem::summarise(sim, g.diameter, o.zeroPlaneDepth);
    const auto& p = sim.particles();
    std::ofstream out(o.makeBed);
    out.precision(17);
    const auto& L = sim.box().length;
    out << "# dim Lx Ly Lz\n"
        << D << " " << L[0] << " " << L[1] << " " << (D == 3 ? L[2] : 0.0) << "\n"
        << p.size() << "\n";
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double density = p.mass[i] / dem::Particles<D>::sphereMass(p.radius[i], 1.0);
        out << p.position[i][0] << " " << p.position[i][1] << " "
            << (D == 3 ? p.position[i][D - 1] : 0.0) << " " << 2.0 * p.radius[i] << " " << density
            << "\n";
    }
    std::vector<double> exposed;
    dem::ExposureMap<D>(sim.box(), 0.1 * g.diameter * (1.0 - 0.5 * g.diameterSpread))
        .compute(p, exposed);
    std::ofstream ids(o.makeBed + ".exposed");
    long count = 0;
    for (std::size_t i = 0; i < exposed.size(); ++i)
    {
        if (exposed[i] > 0.0)
        {
            ids << i + 1 << "\n";
            ++count;
        }
    }
    if (!out || !ids)
    {
        std::cerr << "demSettle: cannot write " << o.makeBed << "\n";
        return 1;
    }
    std::cout << "grains=" << p.size() << " exposed=" << count
              << " surfaceHeight=" << summary.surfaceHeight << " zeroPlane=" << summary.zeroPlane
              << " maxSpeed=" << summary.maxSpeed << " criticalTimeStep=" << sim.criticalTimeStep()
              << " normalStiffness=" << sim.normalStiffness() << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const Options o = parse(argc, argv);
    if (!o.makeBed.empty())
    {
        try
        {
            return o.dim == 3 ? makeBed<3>(o) : makeBed<2>(o);
        }
        catch (const std::exception& e)
        {
            std::cerr << "demSettle: " << e.what() << "\n";
            return 1;
        }
    }
    auto in = dataLines(o.input);
    int dim = 0;
    double length[3];
    in >> dim >> length[0] >> length[1] >> length[2];
    try
    {
        if (dim == 2)
        {
            return run<2>(o, in, length);
        }
        if (dim == 3)
        {
            return run<3>(o, in, length);
        }
        std::cerr << "demSettle: dimension must be 2 or 3, got " << dim << "\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "demSettle: " << e.what() << "\n";
        return 1;
    }
}
