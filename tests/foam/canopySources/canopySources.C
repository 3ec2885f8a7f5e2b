// The canopy sources of k-epsilon (foamCoupling/CanopyKEpsilon.H) against their formulas, cell by
// cell, on the porous bed's own flow (WindFlow with coupling/bed porous):
//     k:        K (betaP |U - u_p|^2 - betaD k)
//     epsilon:  K (Ceps4 betaP |U - u_p|^2 epsilon/max(k, betaP |U - u_p|^2 / betaD)
//                  - Ceps5 betaD epsilon)
// with non-uniform K, u_p, U, k and epsilon set by this program. The explicit parts are the
// matrices' sources (-V times the term), the implicit sinks their diagonals (-V times the
// coefficient). Then a few steps of the flow: k and epsilon stay positive and finite, k sinks
// where the drag coefficient is large (the cascade short-circuited), the bed's surface is found
// where a given solid fraction falls to half its largest value, and epsilon above it is at least
// the log layer's Cmu^(3/4) k^(3/2) / (kappa z).
//
// usage: canopySources -case DIR BETAP BETAD CEPS4 CEPS5
//   the four values the case's canopyKEpsilonCoeffs give (or Sanz's defaults when it gives none).
// Prints the largest relative differences; exit status 0 when each is below 1e-12.
#include "CanopyKEpsilon.H"
#include "WindFlow.H"

#include "Time.H"
#include "argList.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

namespace
{

// Reaches the protected source terms of the model under test.
struct SourceProbe : entrain::PhaseCanopyKEpsilon
{
    static Foam::tmp<Foam::fvScalarMatrix> k(const entrain::PhaseCanopyKEpsilon& model)
    {
        return (model.*(&SourceProbe::kSource))();
    }
    static Foam::tmp<Foam::fvScalarMatrix> epsilon(const entrain::PhaseCanopyKEpsilon& model)
    {
        return (model.*(&SourceProbe::epsilonSource))();
    }
};

double relativeDifference(double value, double expected)
{
    return std::abs(value - expected) / std::max(std::abs(expected), 1e-300);
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace Foam;
    argList::addArgument("betaP");
    argList::addArgument("betaD");
    argList::addArgument("Ceps4");
    argList::addArgument("Ceps5");
    argList args(argc, argv);
    const double betaP = args.get<double>(1), betaD = args.get<double>(2);
    const double ceps4 = args.get<double>(3), ceps5 = args.get<double>(4);
    Time runTime(Time::controlDictName, args);

    entrain::WindFlow flow(runTime, true);
    if (!flow.canopySources())
    {
        std::cout << "FAIL: the flow did not select canopyKEpsilon\n";
        return 1;
    }
    fvMesh& mesh = flow.mesh();
    const auto& model =
        mesh.lookupObject<entrain::PhaseCanopyKEpsilon>(turbulenceModel::propertiesName);

    // Fields that vary from cell to cell (and K = 0 in the top tenth: no grains there).
    const vectorField& centres = mesh.C().primitiveField();
    const double top = flow.top(), height = flow.height();
    scalarField& K = flow.dragCoefficient().primitiveFieldRef();
    vectorField& drive = flow.source().primitiveFieldRef();
    vectorField& U = const_cast<volVectorField&>(flow.U()).primitiveFieldRef();
    scalarField& k = mesh.lookupObjectRef<volScalarField>("k").primitiveFieldRef();
    scalarField& epsilon = mesh.lookupObjectRef<volScalarField>("epsilon").primitiveFieldRef();
    forAll(K, cell)
    {
        const double s = (top - centres[cell].y()) / height, x = centres[cell].x();
        K[cell] = s < 0.1 ? 0.0 : 4e4 * s * s * (1.2 + std::sin(700 * x));
        const vector grain(0.05 * std::cos(300 * x), -0.02 * s, 0);
        drive[cell] = K[cell] * grain;
        U[cell] = vector(3 * (1 - s) + 0.1 * std::sin(900 * x), 0.2 * s * std::cos(500 * x), 0);
        k[cell] = 0.09 * (1 + s + 0.3 * std::sin(400 * x));
        epsilon[cell] = 2.0 * (0.5 + s * s);
    }

    const tmp<fvScalarMatrix> kEqn = SourceProbe::k(model);
    const tmp<fvScalarMatrix> epsilonEqn = SourceProbe::epsilon(model);
    const scalarField& V = mesh.V().field();
    double worst[4] = {0, 0, 0, 0};
    label withDrag = 0;
    forAll(K, cell)
    {
        const double slip2 = magSqr(U[cell] - (K[cell] > 0 ? drive[cell] / K[cell] : U[cell]));
        const double terms[4][2] = {
            {-kEqn().source()[cell] / V[cell], K[cell] * betaP * slip2},
            {-kEqn().diag()[cell] / V[cell], K[cell] * betaD},
            {-epsilonEqn().source()[cell] / V[cell], K[cell] * ceps4 * betaP * slip2 *
                                                         epsilon[cell] /
                                                         std::max(k[cell], betaP * slip2 / betaD)},
            {-epsilonEqn().diag()[cell] / V[cell], K[cell] * ceps5 * betaD}};
        for (int t = 0; t < 4; ++t)
        {
            const double d =
                K[cell] > 0 ? relativeDifference(terms[t][0], terms[t][1]) : std::abs(terms[t][0]);
            worst[t] = std::max(worst[t], d);
        }
        withDrag += K[cell] > 0;
    }
    const char* names[4] = {"k source", "k sink", "epsilon source", "epsilon sink"};
    bool pass = withDrag > 0;
    for (int t = 0; t < 4; ++t)
    {
        std::cout << "canopySources: " << names[t] << ": largest relative difference " << worst[t]
                  << " over " << K.size() << " cells (" << withDrag << " with grains)\n";
        pass = pass && worst[t] < 1e-12;
    }

    // A few steps of the whole flow: the sinks are implicit, so k and epsilon stay positive and
    // finite however large K dt is (K dt up to 20 here), and k falls where K is largest. The bed:
    // a solid fraction of 0.6 up to y = 50 mm falling linearly to 0 at 70 mm, so that its surface
    // (half the largest plan-averaged solid fraction) is at 60 mm, where the length-scale bound
    // starts.
    scalarField& alpha = flow.fluidFraction().primitiveFieldRef();
    forAll(alpha, cell)
    {
        const double y = centres[cell].y();
        alpha[cell] = 1.0 - 0.6 * std::min(std::max((0.07 - y) / 0.02, 0.0), 1.0);
    }
    flow.fluidFraction().correctBoundaryConditions();
    forAll(epsilon, cell) // (far below the bound above the bed: the bound must raise it)
    {
        if (centres[cell].y() > 0.08)
        {
            epsilon[cell] = 1e-6;
        }
    }
    const double dt = runTime.deltaTValue();
    label deepest = 0;
    forAll(K, cell)
    {
        if (K[cell] > K[deepest])
        {
            deepest = cell;
        }
    }
    const double kDeepest = k[deepest];
    for (int step = 0; step < 5; ++step)
    {
        ++runTime;
        flow.solve();
    }
    const scalarField& kNow = mesh.lookupObject<volScalarField>("k").primitiveField();
    const scalarField& epsilonNow = mesh.lookupObject<volScalarField>("epsilon").primitiveField();
    const bool bounded = gMin(kNow) > 0 && gMin(epsilonNow) > 0 && std::isfinite(gMax(kNow)) &&
                         std::isfinite(gMax(epsilonNow));
    std::cout << "canopySources: after 5 steps of " << dt << " s (K dt up to " << gMax(K) * dt
              << "): k in [" << gMin(kNow) << ", " << gMax(kNow) << "], epsilon in ["
              << gMin(epsilonNow) << ", " << gMax(epsilonNow) << "]; k where K is largest "
              << kNow[deepest] << " (" << kDeepest << " at the start)\n";
    pass = pass && bounded && kNow[deepest] < 0.5 * kDeepest;
    // the length-scale bound above the surface: epsilon >= Cmu^(3/4) k^(3/2) / (kappa (y - y_s))
    const double surface = model.surfaceHeight();
    // the pores' length: sqrt(nu / K_b) with K_b the largest plan average of K over a layer
    double largestLayer = 0;
    {
        std::vector<std::pair<double, double>> rows; // (y, K V) sorted by height
        forAll(K, cell)
        {
            rows.emplace_back(centres[cell].y(), K[cell] * V[cell]);
        }
        std::sort(rows.begin(), rows.end());
        for (std::size_t a = 0; a < rows.size();)
        {
            std::size_t b = a;
            double sum = 0, volume = 0;
            for (; b < rows.size() && rows[b].first - rows[a].first < 1e-9; ++b)
            {
                sum += rows[b].second;
            }
            forAll(K, cell)
            {
                volume += std::abs(centres[cell].y() - rows[a].first) < 1e-9 ? V[cell] : 0.0;
            }
            largestLayer = std::max(largestLayer, sum / volume);
            a = b;
        }
    }
    const double pores = std::sqrt(1.5e-5 / largestLayer);
    double worstBound = HUGE_VAL;
    forAll(kNow, cell)
    {
        const double length = 0.41 * (std::max(centres[cell].y() - surface, 0.0) + pores);
        const double bound = std::pow(0.09, 0.75) * std::pow(kNow[cell], 1.5) / length;
        worstBound = std::min(worstBound, epsilonNow[cell] / bound);
    }
    std::cout << "canopySources: the bed's surface at y = " << surface
              << " m (expected 0.06), the pores' length " << model.poreScale() << " m (expected "
              << pores << "); epsilon over its bound: at least " << worstBound
              << " (1: on the bound)"
              << "\n";
    // (some cells sit on the bound: it was active)
    pass = pass && std::abs(surface - 0.06) < 1e-9 &&
           std::abs(model.poreScale() - pores) < 1e-12 * pores && std::abs(worstBound - 1) < 1e-12;
    std::cout << (pass ? "PASS" : "FAIL") << ": canopy sources\n";
    return pass ? 0 : 1;
}
