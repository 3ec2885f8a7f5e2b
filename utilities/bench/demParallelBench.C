// Parallel benchmark of libdem's slab decomposition (docs/parallel.md): a bed of grains packed on
// a lattice on the floor (2D hexagonal, 3D face-centred layers), neighbours touching or slightly
// overlapping, every grain given a small velocity, settled for a few steps, then timed. It runs
// the bed first serially on every rank at once (the one-core rate, with every core busy as in the
// parallel run; --no-serial skips it), then decomposed over all ranks, and prints the grains and
// ghosts of each rank, the wall times, particle-steps per second, the parallel efficiency
// rate_N / (N rate_1) and the traffic per rank and step of the timed steps.
//   mpirun -np 2 demParallelBench [--dim 2|3] [--columns 150] [--rows 20] [--layers 25]
//                                 [--settle 200] [--steps 4000] [--no-serial]
//   mpirun -np 2 demParallelBench --pingpong   (latency and bandwidth between ranks 0 and 1)
// The last line printed (rank 0) is machine-readable:
//   RESULT dim grains ranks steps serial_s parallel_s efficiency max_ghosts msgs/rank/step
//          bytes/rank/step wait_s redistribute_s rebuilds slab_m cutoff_m
#include "Decomposition.H"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
constexpr double d = 200e-6;     // [m] Table 1
constexpr double density = 2650; // [kg/m^3]

struct Options
{
    int dim = 2;
    int columns = 150, rows = 20, layers = 25; // along x, y (up) and, in 3D, z
    long settle = 200, steps = 4000;
    bool serial = true;
};

// Diameters d (1 +- 0.05) in a fixed pattern (a monodisperse packing crystallises), and small
// velocities in another, so that the bed is shaken and contacts open and close.
double radiusOf(int i, int j, int k)
{
    return 0.5 * d * (0.95 + 0.1 * ((i * 7 + j * 13 + k * 5) % 11) / 10.0);
}
double kick(int a, int m, double scale)
{
    return scale * ((a % m) / (0.5 * (m - 1)) - 1.0);
}

dem::Simulation<2> bed2(const Options& o)
{
    const double spacing = d; // centre distance; grains of d (1 +- 0.05) overlap or nearly touch
    dem::EngineSettings<2> s;
    s.stiffnessScale = 1e-3; // as the bed creation settles (docs/bed.md)
    dem::Box<2> box;
    box.length = dem::Vec<2>(o.columns * spacing, 2.0 * o.rows * spacing);
    const double rowHeight = spacing * std::sqrt(0.75);
    dem::Simulation<2> sim(box, dem::ContactParameters{}, s);
    for (int j = 0; j < o.rows; ++j)
    {
        for (int i = 0; i < o.columns; ++i)
        {
            const double x = (i + 0.5 * (j % 2)) * spacing;
            const auto g =
                sim.addGrain(dem::Vec<2>(x, 0.55 * d + j * rowHeight), radiusOf(i, j, 0), density);
            sim.particles().velocity[g][0] = kick(i * 17 + j * 5, 21, 0.1);
            sim.particles().velocity[g][1] = kick(i * 3 + j * 11, 19, 0.1);
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

// Square layers in x-z, each shifted by half a spacing in x and z from the one below and lifted
// by spacing / sqrt(2), so that a grain touches four below and four above (face-centred cubic).
dem::Simulation<3> bed3(const Options& o)
{
    const double spacing = d;
    dem::EngineSettings<3> s;
    s.stiffnessScale = 1e-3;
    dem::Box<3> box;
    box.length = dem::Vec<3>(o.columns * spacing, 2.0 * o.rows * spacing, o.layers * spacing);
    const double rowHeight = spacing * std::sqrt(0.5);
    dem::Simulation<3> sim(box, dem::ContactParameters{}, s);
    for (int j = 0; j < o.rows; ++j)
    {
        for (int k = 0; k < o.layers; ++k)
        {
            for (int i = 0; i < o.columns; ++i)
            {
                const double shift = 0.5 * (j % 2) * spacing;
                const dem::Vec<3> x(i * spacing + shift, 0.55 * d + j * rowHeight,
                                    k * spacing + shift);
                const auto g = sim.addGrain(x, radiusOf(i, j, k), density);
                auto& v = sim.particles().velocity[g];
                v[0] = kick(i * 17 + j * 5 + k * 3, 21, 0.1);
                v[1] = kick(i * 3 + j * 11 + k * 7, 19, 0.1);
                v[2] = kick(i * 5 + j * 2 + k * 13, 17, 0.1);
            }
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

double seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double maxOver(double v)
{
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return v;
}

// Half the round trip of messages of doubles between ranks 0 and 1, as the decomposition sends
// them (MPI_Isend, probe, receive): the latency per message and the bandwidth of the model in
// docs/parallel.md. Prints "PINGPONG bytes seconds_per_message" per size.
int pingPong()
{
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size < 2)
    {
        return 1;
    }
    for (const int doubles : {1, 16, 1024, 8192, 65536, 262144})
    {
        std::vector<double> buffer(doubles, 1.0);
        const int repeats = doubles > 10000 ? 200 : 5000;
        std::vector<double> times;
        for (int trial = 0; trial < 3; ++trial)
        {
            MPI_Barrier(MPI_COMM_WORLD);
            const double t0 = seconds();
            for (int k = 0; k < repeats && rank < 2; ++k)
            {
                const int other = 1 - rank;
                MPI_Request request;
                if (rank == 0)
                {
                    MPI_Isend(buffer.data(), doubles, MPI_DOUBLE, other, 1, MPI_COMM_WORLD,
                              &request);
                    MPI_Wait(&request, MPI_STATUS_IGNORE);
                }
                MPI_Status status;
                MPI_Probe(other, 1, MPI_COMM_WORLD, &status);
                MPI_Recv(buffer.data(), doubles, MPI_DOUBLE, other, 1, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
                if (rank == 1)
                {
                    MPI_Isend(buffer.data(), doubles, MPI_DOUBLE, other, 1, MPI_COMM_WORLD,
                              &request);
                    MPI_Wait(&request, MPI_STATUS_IGNORE);
                }
            }
            times.push_back((seconds() - t0) / (2.0 * repeats));
        }
        std::sort(times.begin(), times.end());
        if (rank == 0)
        {
            std::printf("PINGPONG %zu %.4g\n", doubles * sizeof(double), times[1]);
        }
    }
    return 0;
}

template <int D> int run(const Options& o, dem::Simulation<D> (*build)(const Options&))
{
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const double grains =
        static_cast<double>(o.columns) * o.rows * (D == 3 ? static_cast<double>(o.layers) : 1.0);

    // One core: the whole bed on each rank, all ranks at once, after the same settle.
    double serialTime = std::nan("");
    if (o.serial)
    {
        auto serial = build(o);
        serial.run(o.settle);
        MPI_Barrier(MPI_COMM_WORLD);
        const double t0 = seconds();
        serial.run(o.steps);
        serialTime = maxOver(seconds() - t0);
    }
    const double serialRate = grains * o.steps / serialTime;

    auto sim = build(o);
    dem::Decomposition<D> parts(sim, MPI_COMM_WORLD);
    sim.run(o.settle);
    const dem::Traffic before = parts.traffic();
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = seconds();
    sim.run(o.steps);
    const double localTime = seconds() - t0;
    const double parallelTime = maxOver(localTime);
    const double parallelRate = grains * o.steps / parallelTime;

    // Traffic of the timed steps only.
    const auto& after = parts.traffic();
    const double messages = static_cast<double>(after.messages - before.messages);
    const double bytes = static_cast<double>(after.bytes - before.bytes);
    const double wait = after.waitSeconds - before.waitSeconds;
    const double redistribute = after.redistributeSeconds - before.redistributeSeconds;
    const long rebuilds = after.rebuilds - before.rebuilds;
    for (int r = 0; r < size; ++r)
    {
        if (r == rank)
        {
            std::printf(
                "rank %d: %zu grains, %zu ghosts, %ld migrated, %ld rebuilds, %.0f messages,"
                " %.3g MB sent, %.3f s (%.3f s in messages, %.3f s redistributing)\n",
                rank, sim.ownedGrains(), parts.ghosts(), after.migrated - before.migrated, rebuilds,
                messages, bytes / 1e6, localTime, wait, redistribute);
            std::fflush(stdout);
        }
        MPI_Barrier(MPI_COMM_WORLD);
    }
    const double maxGhosts = maxOver(static_cast<double>(parts.ghosts()));
    const double maxMessages = maxOver(messages), maxBytes = maxOver(bytes);
    const double maxWait = maxOver(wait), maxRedistribute = maxOver(redistribute);
    if (rank == 0)
    {
        std::printf("grains %.0f steps %ld (after %ld settling) ranks %d\n", grains, o.steps,
                    o.settle, size);
        std::printf("serial   %.3f s  %.3g particle-steps/s (one core, all cores busy)\n",
                    serialTime, serialRate);
        std::printf("parallel %.3f s  %.3g particle-steps/s  efficiency %.2f\n", parallelTime,
                    parallelRate, parallelRate / (size * serialRate));
        std::printf("RESULT %d %.0f %d %ld %.4f %.4f %.3f %.0f %.3f %.0f %.4f %.4f %ld %.6g %.6g\n",
                    D, grains, size, o.steps, serialTime, parallelTime,
                    parallelRate / (size * serialRate), maxGhosts, maxMessages / o.steps,
                    maxBytes / o.steps, maxWait, maxRedistribute, rebuilds,
                    sim.box().length[0] / size, parts.cutoff());
    }
    return 0;
}
} // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    Options o;
    for (int a = 1; a < argc; ++a)
    {
        const std::string key = argv[a];
        const char* value = a + 1 < argc ? argv[a + 1] : "0";
        if (key == "--pingpong")
        {
            const int status = pingPong();
            MPI_Finalize();
            return status;
        }
        if (key == "--no-serial")
        {
            o.serial = false;
            continue;
        }
        if (key == "--dim")
            o.dim = std::atoi(value);
        else if (key == "--columns")
            o.columns = std::atoi(value);
        else if (key == "--rows")
            o.rows = std::atoi(value);
        else if (key == "--layers")
            o.layers = std::atoi(value);
        else if (key == "--settle")
            o.settle = std::atol(value);
        else if (key == "--steps")
            o.steps = std::atol(value);
        else
        {
            std::fprintf(stderr, "demParallelBench: unknown option %s\n", key.c_str());
            MPI_Abort(MPI_COMM_WORLD, 2);
        }
        ++a;
    }
    const int status = o.dim == 3 ? run<3>(o, bed3) : run<2>(o, bed2);
    MPI_Finalize();
    return status;
}
