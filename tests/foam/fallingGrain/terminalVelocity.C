// A single grain released at rest in still air in a tall box reaches the Schiller–Naumann terminal
// velocity, through the coupled modes' own parts: the flow (WindFlow) on the case's mesh, the
// velocity at the grain and the drag's reaction (GrainFlowExchange), the drag (dem::WindDrag).
//
// usage: terminalVelocity -case DIR oneWay|twoWay 2|3
// The case (made by testFallingGrain from this folder) is a box 150 mm high, periodic in x (and
// z in 3D), its cells 2 mm wide; d = 80 um, so that Re = 2.2 at the terminal speed and the
// Schiller–Naumann correction (1.25) matters. Checks, each within 2 %:
//   oneWay  the grain's speed after 5 relaxation times equals the terminal velocity v_t solving
//           g = v f(Re(v)) / T_p;
//   twoWay  the grain's speed relative to the air at its centre equals v_t (the air in its cell,
//           7 % of the grain's mass in 3D, is pushed down a little), and the momentum the grain
//           received equals what the air lost, to 1e-10 of it, every fluid step.
// Prints the numbers; exit status 0 when every check passes.

#include "Entrainment.H"
#include "GrainFlowExchange.H"
#include "Simulation.H"
#include "WindFlow.H"

#include "Time.H"
#include "argList.H"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{

constexpr double diameter = 80e-6;
constexpr double density = 2650;

// g = v f(Re) / T_p by fixed-point iteration (f grows with v, so the iteration contracts).
double terminalVelocity(const dem::FluidProperties& fluid, double g)
{
    const double tp = dem::drag::relaxationTime(density, diameter, fluid);
    double v = g * tp;
    for (int k = 0; k < 200; ++k)
    {
        v = g * tp / dem::drag::schillerNaumann(diameter * v / fluid.kinematicViscosity);
    }
    return v;
}

template <int D> int run(Foam::Time& runTime, bool twoWay)
{
    entrain::WindFlow flow(runTime);
    const Foam::boundBox& bounds = flow.mesh().bounds();
    dem::Box<D> box;
    box.length[0] = bounds.span().x();
    box.length[dem::verticalAxis] = bounds.max().y();
    if (D == 3)
    {
        box.length[dem::spanwiseAxis] = bounds.span().z();
    }
    // The grain touches nothing: the contact stiffness only bounds the DEM step, so a soft one
    // keeps the sub-steps few.
    dem::ContactParameters soft;
    soft.normalStiffness = soft.tangentialStiffness = 2.0;
    dem::Simulation<D> sim(box, soft);
    dem::Vec<D> start = 0.5 * box.length;
    start[dem::verticalAxis] = 0.95 * box.length[dem::verticalAxis];
    sim.addGrain(start, 0.5 * diameter, density);

    const dem::FluidProperties fluid{1.225, 1.5e-5};
    dem::LogLawWind still{0.0, 0.4, diameter / 30, 0.0};
    // A lone grain is always exposed: its exposure needs computing once.
    dem::WindDrag<D> drag(still, fluid, 0.1 * diameter, 100000000, box);
    drag.useFluidVelocity(true);
    sim.addForceHook([&](dem::Simulation<D>& s) { drag.apply(s); });
    entrain::GrainFlowExchange<D> exchange(flow, box, diameter / 30);

    const double g = 9.81;
    const double vt = terminalVelocity(fluid, g);
    const double tp = dem::drag::relaxationTime(density, diameter, fluid);
    const double fluidStep = runTime.deltaTValue();
    const int interval = static_cast<int>(std::ceil(fluidStep / (0.2 * sim.criticalTimeStep())));
    sim.setTimeStep(fluidStep / interval);
    const long steps = std::lround(5 * tp / fluidStep);
    double worst = 0.0;
    for (long k = 0; k < steps; ++k)
    {
        ++runTime;
        exchange.interpolate(sim.particles(), sim.ownedGrains());
        drag.clearImpulses(sim.particles());
        sim.run(interval);
        if (twoWay)
        {
            worst = std::max(
                worst,
                exchange.deposit(sim.particles(), sim.ownedGrains(), fluid.density, fluidStep)
                    .relativeError());
        }
        flow.solve();
    }
    exchange.interpolate(sim.particles(), sim.ownedGrains());
    const double v = -sim.particles().velocity[0][dem::verticalAxis];
    const double slip = v + sim.particles().fluidVelocity[0][dem::verticalAxis];
    std::cout << "terminalVelocity " << D << "D " << (twoWay ? "twoWay" : "oneWay") << ": after "
              << 5 * tp << " s (5 T_p) the grain falls at " << v << " m/s, the air at it moves at "
              << sim.particles().fluidVelocity[0][dem::verticalAxis] << " m/s, slip " << slip
              << " m/s; Schiller-Naumann terminal velocity " << vt << " m/s (Re "
              << diameter * vt / fluid.kinematicViscosity << ")";
    if (twoWay)
    {
        std::cout << "; momentum exchanged to " << worst << " relative at worst";
    }
    std::cout << std::endl;
    bool ok = true;
    auto check = [&](bool pass, const char* what)
    {
        if (!pass)
        {
            std::cout << "FAIL: " << what << std::endl;
            ok = false;
        }
    };
    check(std::abs((twoWay ? slip : v) / vt - 1) < 0.02,
          twoWay ? "slip velocity not within 2 % of v_t" : "fall speed not within 2 % of v_t");
    if (twoWay)
    {
        check(worst < 1e-10, "momentum not exchanged to 1e-10");
        check(std::abs(sim.particles().fluidVelocity[0][dem::verticalAxis]) > 1e-6 * vt,
              "the air did not feel the grain");
    }
    return ok ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
    Foam::argList::addArgument("mode", "oneWay or twoWay");
    Foam::argList::addArgument("dimension", "2 (the case's mesh is one cell deep) or 3");
    Foam::argList::noParallel();
    Foam::argList args(argc, argv);
    Foam::Time runTime(Foam::Time::controlDictName, args);
    const Foam::word mode = args.get<Foam::word>(1);
    if (mode != "oneWay" && mode != "twoWay")
    {
        std::cerr << "terminalVelocity: mode must be oneWay or twoWay, got " << mode << std::endl;
        return 2;
    }
    const Foam::label dimension = args.get<Foam::label>(2);
    if (dimension != 2 && dimension != 3)
    {
        std::cerr << "terminalVelocity: dimension must be 2 or 3, got " << dimension << std::endl;
        return 2;
    }
    return dimension == 3 ? run<3>(runTime, mode == "twoWay") : run<2>(runTime, mode == "twoWay");
}
