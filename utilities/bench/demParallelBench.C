// Parallel benchmark of libdem's slab decomposition (docs/parallel.md): a 2D bed of grains packed
// on a hexagonal lattice on the floor, slightly overlapping and shaken (every grain in contact),
// run first serially on every rank at once (the one-core rate, with every core busy as in the
// parallel run), then decomposed over all ranks. Prints the grains and ghosts of each rank, the
// wall times, particle-steps per second and the parallel efficiency rate_N / (N rate_1).
//   mpirun -np 2 demParallelBench [--columns 150] [--rows 20] [--steps 4000]
#include "Decomposition.H"

#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
constexpr double d = 200e-6;     // [m] Table 1
constexpr double density = 2650; // [kg/m^3]

dem::Simulation<2> lattice(int columns, int rows)
{
    const double spacing = d; // centre distance; grains of d (1 +- 0.05) overlap or nearly touch
    dem::EngineSettings<2> s;
    s.stiffnessScale = 1e-3; // as the bed creation settles (docs/bed.md)
    dem::Box<2> box;
    box.length = dem::Vec<2>(columns * spacing, 2.0 * rows * spacing);
    const double rowHeight = spacing * std::sqrt(0.75);
    dem::Simulation<2> sim(box, dem::ContactParameters{}, s);
    for (int j = 0; j < rows; ++j)
    {
        for (int i = 0; i < columns; ++i)
        {
            // Diameters d (1 +- 0.05) in a fixed pattern; a monodisperse 2D packing crystallises.
            const double r = 0.5 * d * (0.95 + 0.1 * ((i * 7 + j * 13) % 11) / 10.0);
            const double x = (i + 0.5 * (j % 2)) * spacing;
            const auto g = sim.addGrain(dem::Vec<2>(x, 0.55 * d + j * rowHeight), r, density);
            sim.particles().velocity[g][0] = 0.1 * (((i * 17 + j * 5) % 21) / 10.0 - 1.0);
            sim.particles().velocity[g][1] = 0.1 * (((i * 3 + j * 11) % 19) / 9.0 - 1.0);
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
} // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    int columns = 150, rows = 20;
    long steps = 4000;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        const std::string key = argv[a];
        if (key == "--columns")
            columns = std::atoi(argv[a + 1]);
        else if (key == "--rows")
            rows = std::atoi(argv[a + 1]);
        else if (key == "--steps")
            steps = std::atol(argv[a + 1]);
    }
    const double grains = static_cast<double>(columns) * rows;

    // One core: the whole bed on each rank, all ranks at once.
    auto serial = lattice(columns, rows);
    MPI_Barrier(MPI_COMM_WORLD);
    double t0 = seconds();
    serial.run(steps);
    double serialTime = seconds() - t0;
    MPI_Allreduce(MPI_IN_PLACE, &serialTime, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    const double serialRate = grains * steps / serialTime;

    auto sim = lattice(columns, rows);
    dem::Decomposition<2> parts(sim, MPI_COMM_WORLD);
    MPI_Barrier(MPI_COMM_WORLD);
    t0 = seconds();
    sim.run(steps);
    const double localTime = seconds() - t0;
    double parallelTime = localTime;
    MPI_Allreduce(MPI_IN_PLACE, &parallelTime, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    const double parallelRate = grains * steps / parallelTime;

    const auto& traffic = parts.traffic();
    for (int r = 0; r < size; ++r)
    {
        if (r == rank)
        {
            std::printf("rank %d: %zu grains, %zu ghosts, %ld migrated, %ld rebuilds, %ld messages,"
                        " %.3g MB sent, %.3f s (%.3f s in messages, %.3f s redistributing)\n",
                        rank, sim.ownedGrains(), parts.ghosts(), traffic.migrated, traffic.rebuilds,
                        traffic.messages, traffic.bytes / 1e6, localTime, traffic.waitSeconds,
                        traffic.redistributeSeconds);
            std::fflush(stdout);
        }
        MPI_Barrier(MPI_COMM_WORLD);
    }
    if (rank == 0)
    {
        std::printf("grains %.0f steps %ld ranks %d\n", grains, steps, size);
        std::printf("serial   %.3f s  %.3g particle-steps/s (one core, all cores busy)\n",
                    serialTime, serialRate);
        std::printf("parallel %.3f s  %.3g particle-steps/s  efficiency %.2f\n", parallelTime,
                    parallelRate, parallelRate / (size * serialRate));
    }
    MPI_Finalize();
    return 0;
}
