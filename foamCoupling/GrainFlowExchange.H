// The exchange between the grains and the solved wind (DESIGN §5).
//
// Fluid velocity at a grain: the grain's centre is located in a cell of the channel (a cached
// cell per grain, checked first, then its neighbours, then an octree search of the mesh; the
// periodic directions are wrapped into the mesh and a centre outside the channel is moved onto
// its nearest face, below the bed wall onto the bed). In the cells on the bed wall the velocity
// follows the rough-wall log law through the cell centre, U_c ln((y-y0+z0)/z0) /
// ln((y_c-y0+z0)/z0), the profile the wall function (nutkAtmRoughWallFunction) assumes inside that
// cell, zero at the wall and below it; elsewhere it is OpenFOAM's cell-point interpolation.
//
// Two-way coupling: the drag impulses the grains received during a fluid step's DEM sub-steps
// are taken out of the cells that hold the grains, as the explicit source
//     s_c = - sum_{i in c} J_i / (rho_f V_c dt_f)     [m/s^2]
// so that what the grains gain the fluid loses, to round-off (balance() reports both sums).
//
// The porous bed (porous(): coupling/bed porous; docs/coupling.md, "The porous bed"): the mesh
// reaches into the bed and the flow is the volume-averaged one of WindFlow. A grain's share of a
// cell is its stencil: the column of cells through its centre that a sphere of radius r + b_v
// about its centre spans (b_v: coupling/kernelHeight d), each with the fraction of that sphere's
// volume between the cell's bottom and top (exact slices, renormalised to 1 over the cells inside
// the mesh). Across the bed the mapping is thus compact: nothing of a grain reaches beyond
// r + b_v. The smoothing kernel (KernelSmoothing.H) then spreads what the stencils put into the
// cells along the bed, by kernelWidth. The stencils are built when the grains have moved since
// the last build: once per fluid step (its mapping and its reading at the step's start, its
// deposit and the next step's mapping at its end), once for a whole spin-up over held grains.
// Each fluid step, mapSolids puts the grains' volumes into the
// flow's fluid fraction; interpolate gives every grain inside the mesh the filtered velocity (the
// cells' velocities averaged by the kernel, then by its stencil: the mean over its own height) and
// the solid fraction its stencil sees, and marks it exposed (1) or, below or above the mesh, not
// (0): no exposure rule, the flow's decay into the bed does the shielding. depositPorous spreads
// the grains' drag coefficients K_i and K_i u_i by the stencils and the kernel (totals exact to
// round-off), for the flow's implicit drag -K (U - u_p); u_i is the velocity that gives the
// impulse J_i the grain received in the step at its filtered velocity v_i,
// K_i (v_i - u_i) dt = J_i. Reading (stencil, then kernel) being the transpose of spreading, the
// flow then loses the grains' impulses plus sum_i K_i (v_i(new) - v_i) dt, the change of the
// filtered velocity over the step: zero in a steady flow, and of either sign.
#pragma once

#include "Box.H"
#include "KernelSmoothing.H"
#include "Particles.H"
#include "WindFlow.H"

#include "meshSearch.H"

#include <memory>
#include <vector>

namespace entrain
{

// [-] the densest packing of equal spheres (Kepler's, pi / sqrt(18)): the porous bed's bound of a
// cell's solid fraction
constexpr double densestPacking = 0.7405;

// [m] the porous bed's mapping: the kernel's standard deviation along the bed, and the height
// added to each grain's radius across it
struct KernelWidths
{
    double along = 0.0;
    double across = 0.0;
};

struct MomentumBalance
{
    double grains = 0.0;    // [N s] streamwise drag impulse the grains received
    double fluid = 0.0;     // [N s] streamwise momentum the source gives the fluid over dt_f
    double magnitude = 0.0; // [N s] sum of |J_i| (the scale of the round-off)
    // |grains + fluid| relative to the impulses' magnitude
    double relativeError() const
    {
        return magnitude > 0 ? std::abs(grains + fluid) / magnitude : 0.0;
    }
};

template <int D> class GrainFlowExchange
{
public:
    // z0 [m] the roughness length of the bed wall; box the DEM's periodic box, whose x (and z
    // in 3D) extent must match the mesh's.
    GrainFlowExchange(WindFlow& flow, const dem::Box<D>& box, double z0);
    // The porous bed's exchange with its kernel: the flow must be porous.
    GrainFlowExchange(WindFlow& flow, const dem::Box<D>& box, KernelWidths kernel);

    bool porous() const { return kernel_ != nullptr; }

    // Whether interpolate also sets each grain's shear du_x/dy (p.fluidShear; a lift model needs
    // it): the wall bed's from the log law in the cells on the bed wall and the cell-point
    // interpolation of grad U elsewhere, the porous bed's from grad U filtered as the velocity is
    // (the kernel, then the grain's stencil). Off by default (p.fluidShear untouched).
    void computeShear(bool on) { shear_ = on; }
    // Whether interpolate also sets each grain's k and epsilon (p.fluidTke, p.fluidDissipation;
    // the gusts of turbulence kEpsilon need them): the wall bed's from the grain's cell (0 below
    // the bed wall), the porous bed's filtered as the velocity is. The flow's turbulence model
    // must solve k and epsilon (FatalError otherwise). Off by default.
    void computeTurbulence(bool on) { turbulence_ = on; }

    // Porous bed: the flow's fluid fraction from the volumes of grains 0 .. owned-1 (whose centres
    // lie in the mesh), by their stencils and the kernel, its solid fraction bounded by the
    // densest packing. Returns the largest solid fraction of a cell before the bound (all ranks).
    double mapSolids(const dem::Particles<D>& p, std::size_t owned);

    // Sets the fluid velocity at the centres of grains 0 .. owned-1 (p.fluidVelocity). In a
    // parallel run these are this rank's grains, whose slab is this rank's part of the mesh.
    void interpolate(dem::Particles<D>& p, std::size_t owned);

    // Sets the flow's source to minus the drag impulses of grains 0 .. owned-1 over dt [s]
    // (p.dragImpulse; two-way coupling) and returns this rank's balance of the exchange.
    MomentumBalance deposit(const dem::Particles<D>& p, std::size_t owned, double fluidDensity,
                            double dt);
    // Porous bed: the flow's drag coefficient K [1/s] (the sum of dragRate(i) [kg/s] of the
    // grains per volume and fluid density) and K u_p, spread by the kernel. The balance has the
    // grains' impulses only (grains, magnitude): what the flow felt is known after its step.
    template <class DragRate>
    MomentumBalance depositPorous(const dem::Particles<D>& p, std::size_t owned,
                                  double fluidDensity, double dt, DragRate&& dragRate)
    {
        std::vector<double> rate(owned);
        for (std::size_t i = 0; i < owned; ++i)
        {
            rate[i] = dragRate(i);
        }
        return spreadPorous(p, owned, fluidDensity, dt, rate);
    }

    // The explicit source's stiffness: the largest, over the cells, of dt sum_i K_i / (rho_f V_c)
    // with K_i = m_i f(Re_i) / T_i the drag coefficient [kg/s] of each grain given by dragRate
    // (0 for grains that feel no wind) at the cells of the last interpolate. The flow's
    // velocity in a cell relaxes by this fraction per step under the grains' drag: explicit
    // Euler is monotone below 1 and unstable above 2.
    template <class DragRate>
    double sourceStiffness(DragRate&& dragRate, double fluidDensity, double dt) const
    {
        std::vector<double> rate(flow_.mesh().nCells(), 0.0);
        for (std::size_t i = 0; i < cell_.size(); ++i)
        {
            if (cell_[i] >= 0)
            {
                rate[cell_[i]] += dragRate(i);
            }
        }
        double worst = 0.0;
        const Foam::scalarField& volume = flow_.mesh().V();
        for (std::size_t c = 0; c < rate.size(); ++c)
        {
            worst = std::max(worst, rate[c] * dt / (fluidDensity * volume[c]));
        }
        return worst;
    }

    // The cell of each owned grain after interpolate or deposit (this rank's cells).
    const std::vector<Foam::label>& cells() const { return cell_; }

    // The engine renumbered the grains (dem::Simulation::addRenumberHook: new index k holds old
    // index order[k]): the cached cells and the porous bed's stencils follow their grains, so
    // that a grain is looked for in its own cell first and an unmoved bed keeps its stencils.
    void renumber(const std::vector<std::size_t>& order);

private:
    WindFlow& flow_;
    dem::Box<D> box_;
    double z0_;
    bool shear_ = false;
    bool turbulence_ = false;
    // the flow's k or epsilon (FatalError naming wind/turbulence if the flow has none)
    Foam::scalarField turbulenceField(const char* name) const;
    double midDepth_ = 0; // [m] z of the grains' plane in a 2D case
    Foam::meshSearch search_;
    std::vector<Foam::label> cell_;
    std::vector<char> wallCell_;              // 1 for the cells on the bed wall
    std::unique_ptr<KernelSmoothing> kernel_; // (porous bed)

    // The porous bed's stencils: the column of cells a grain's height spans, with the shares of
    // its volume (at most maxLayers cells: a grain and its b_v of 0.5 d span 9 cells of d/4; a
    // finer mesh or a larger b_v that needs more is refused).
    static constexpr int maxLayers = 16;
    struct Stencil
    {
        int size = 0;
        Foam::label cell[maxLayers];
        double weight[maxLayers];
    };
    std::vector<Stencil> stencil_;
    double spreadHeight_ = 0.0; // [m] b_v: the stencils' sphere has the radius r + b_v
    std::vector<Foam::label> cellAbove_, cellBelow_; // -1 at the mesh's bottom and top
    std::vector<double> cellBottom_, cellTop_;       // [m] each cell's extent in y
    void buildColumns();
    // The stencils of grains 0 .. owned-1 from their (located) cells.
    void buildStencils(const dem::Particles<D>& p, std::size_t owned);
    // Locates grains 0 .. owned-1 and builds their stencils, unless they are where (and what) they
    // were at the last build: a fluid step's mapping of the solids and its reading of the
    // velocity see the same positions, and so do its deposit and the next step's mapping.
    void updateStencils(const dem::Particles<D>& p, std::size_t owned);
    std::vector<dem::Vec<D>> stencilPosition_;
    std::vector<double> stencilRadius_;

    // Whether a grain's centre lies in the mesh's height (porous bed: those outside feel no flow).
    bool insideMesh(const dem::Vec<D>& x) const
    {
        return x[dem::verticalAxis] >= flow_.bottom() && x[dem::verticalAxis] <= flow_.top();
    }
    MomentumBalance spreadPorous(const dem::Particles<D>& p, std::size_t owned, double fluidDensity,
                                 double dt, const std::vector<double>& rate);

    Foam::point meshPoint(const dem::Vec<D>& x) const;
    Foam::label locate(std::size_t grain, const Foam::point& x);
    void locateAll(const dem::Particles<D>& p, std::size_t owned);
};

} // namespace entrain
