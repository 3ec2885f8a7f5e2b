// Settle benchmark driver: reads grains from a text file (written by utilities/bench/settle),
// lets them fall onto the bottom wall for a fixed number of steps and prints the throughput in
// particle-steps per second together with physics figures to compare with the peer code.
#include "Simulation.H"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{

void usage()
{
    std::cerr << "usage: demSettle --input FILE --steps N --dt DT [--kn KN] [--kt KT]\n"
                 "                 [--damping BETA] [--friction MU] [--skin SKIN]\n"
                 "FILE: '# dim Lx Ly Lz' comment, 'dim Lx Ly Lz', 'N', then N lines "
                 "'x y z diameter density'\n";
}

struct Options
{
    std::string input;
    long steps = 0;
    double dt = 0.0, kn = 2e6, kt = 2e6, damping = 0.2, friction = 0.3, skin = 0.0;
};

Options parse(int argc, char** argv)
{
    Options o;
    std::map<std::string, std::string> kv;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        kv[argv[a]] = argv[a + 1];
    }
    if (argc % 2 == 0 || !kv.count("--input") || !kv.count("--steps") || !kv.count("--dt"))
    {
        usage();
        std::exit(2);
    }
    o.input = kv["--input"];
    o.steps = std::stol(kv["--steps"]);
    o.dt = std::stod(kv["--dt"]);
    auto num = [&](const char* key, double& v)
    {
        if (kv.count(key))
        {
            v = std::stod(kv[key]);
        }
    };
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
    dem::Simulation<D> sim(box, c, settings);
    long n = 0;
    in >> n;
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
        dem::Vec<D> pos;
        for (int a = 0; a < D; ++a)
        {
            pos[a] = x[a];
        }
        sim.addGrain(pos, 0.5 * d, rho);
    }
    sim.setTimeStep(o.dt);
    sim.step(); // first list build and forces outside the timing
    const auto start = std::chrono::steady_clock::now();
    sim.run(o.steps);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double meanHeight = 0.0;
    for (const auto& x : sim.particles().position)
    {
        meanHeight += x[dem::verticalAxis] / n;
    }
    std::cout << "grains=" << n << " steps=" << o.steps << " dt=" << o.dt
              << " listBuilds=" << sim.neighbours().builds() << " contacts=" << sim.contacts()
              << "\n";
    std::cout << "meanHeight=" << meanHeight << " kineticEnergy=" << sim.energy().kinetic()
              << " maxSpeed=" << sim.maxSpeed() << "\n";
    std::cout << "wallTime=" << wall << " particleStepsPerSecond=" << n * o.steps / wall << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const Options o = parse(argc, argv);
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
