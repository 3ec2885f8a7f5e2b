// Grain <-> flow exchange: cell search, velocity at the grains, the drag's reaction.
#include "GrainFlowExchange.H"

#include "fvcGrad.H"
#include "interpolationCellPoint.H"

#include <algorithm>
#include <cmath>

namespace entrain
{

template <int D>
GrainFlowExchange<D>::GrainFlowExchange(WindFlow& flow, const dem::Box<D>& box, double z0)
    : flow_(flow), box_(box), z0_(z0), search_(flow.mesh(), Foam::polyMesh::FACE_PLANES)
{
    const Foam::fvMesh& mesh = flow.mesh();
    const Foam::boundBox& bounds = mesh.bounds();
    auto requireSpan = [&](int axis, double meshSpan, const char* name)
    {
        if (std::abs(meshSpan - box.length[axis]) > 1e-6 * box.length[axis])
        {
            FatalErrorInFunction << "The mesh spans " << meshSpan << " m along " << name
                                 << " but the bed is " << box.length[axis]
                                 << " m long: the channel's periodic extent must be the bed's "
                                    "(make the mesh from constant/bedGeometry)"
                                 << Foam::exit(Foam::FatalError);
        }
    };
    requireSpan(0, bounds.span().x(), "x");
    if (D == 3)
    {
        requireSpan(dem::spanwiseAxis, bounds.span().z(), "z");
    }
    midDepth_ = 0.5 * (bounds.min().z() + bounds.max().z());
    wallCell_.assign(mesh.nCells(), 0);
    for (Foam::label cell : flow.bed().faceCells())
    {
        wallCell_[cell] = 1;
    }
}

template <int D>
GrainFlowExchange<D>::GrainFlowExchange(WindFlow& flow, const dem::Box<D>& box, KernelWidths kernel)
    : GrainFlowExchange(flow, box, 0.0)
{
    if (!flow.porous())
    {
        FatalErrorInFunction << "the porous bed's exchange needs the porous flow"
                             << Foam::exit(Foam::FatalError);
    }
    kernel_ = std::make_unique<KernelSmoothing>(flow.mesh(), kernel.along, 0.0);
    spreadHeight_ = kernel.across;
    buildColumns();
}

// Each cell's neighbours above and below (across the faces whose normals are vertical: the
// channel's mesh is a column of layers, and slabs along x keep a column on one rank) and its
// extent in y.
template <int D> void GrainFlowExchange<D>::buildColumns()
{
    const Foam::fvMesh& mesh = flow_.mesh();
    const Foam::label cells = mesh.nCells();
    cellAbove_.assign(cells, -1);
    cellBelow_.assign(cells, -1);
    cellBottom_.assign(cells, HUGE_VAL);
    cellTop_.assign(cells, -HUGE_VAL);
    const Foam::vectorField& areas = mesh.faceAreas();
    const Foam::vectorField& centres = mesh.cellCentres();
    for (Foam::label face = 0; face < mesh.nInternalFaces(); ++face)
    {
        if (std::abs(areas[face].y()) < 0.999 * Foam::mag(areas[face]))
        {
            continue;
        }
        Foam::label lower = mesh.faceOwner()[face], upper = mesh.faceNeighbour()[face];
        if (centres[upper].y() < centres[lower].y())
        {
            std::swap(lower, upper);
        }
        cellAbove_[lower] = upper;
        cellBelow_[upper] = lower;
    }
    const Foam::pointField& points = mesh.points();
    for (Foam::label cell = 0; cell < cells; ++cell)
    {
        for (Foam::label point : mesh.cellPoints()[cell])
        {
            cellBottom_[cell] = std::min(cellBottom_[cell], points[point].y());
            cellTop_[cell] = std::max(cellTop_[cell], points[point].y());
        }
    }
}

namespace
{

// The share of a sphere's volume below the height h above its centre, for h in [-r, r]:
// pi (r^2 (h + r) - (h^3 + r^3) / 3) / (4/3 pi r^3).
double sphereShareBelow(double h, double r)
{
    const double x = std::min(std::max(h / r, -1.0), 1.0);
    return 0.25 * (2.0 + 3.0 * x - x * x * x);
}

} // namespace

template <int D>
void GrainFlowExchange<D>::buildStencils(const dem::Particles<D>& p, std::size_t owned)
{
    stencil_.resize(owned);
    for (std::size_t i = 0; i < owned; ++i)
    {
        Stencil& s = stencil_[i];
        s.size = 0;
        if (!insideMesh(p.position[i]))
        {
            continue;
        }
        // the grain's volume spread as that of a sphere of radius r + b_v (compact: none beyond)
        const double y = p.position[i][dem::verticalAxis], r = p.radius[i] + spreadHeight_;
        Foam::label lowest = cell_[i];
        while (cellBelow_[lowest] >= 0 && cellBottom_[lowest] > y - r)
        {
            lowest = cellBelow_[lowest];
        }
        double total = 0.0;
        for (Foam::label cell = lowest; cell >= 0 && cellBottom_[cell] < y + r;
             cell = cellAbove_[cell])
        {
            if (s.size == maxLayers)
            {
                FatalErrorInFunction
                    << "a grain of radius " << p.radius[i] << " m with coupling/kernelHeight "
                    << spreadHeight_ << " m spans more than " << maxLayers
                    << " cells of the mesh across the bed: coarsen the mesh near the bed "
                       "(system/blockMeshDict) or reduce coupling/kernelHeight"
                    << Foam::exit(Foam::FatalError);
            }
            const double share = sphereShareBelow(cellTop_[cell] - y, r) -
                                 sphereShareBelow(cellBottom_[cell] - y, r);
            if (share > 0)
            {
                s.cell[s.size] = cell;
                s.weight[s.size] = share;
                ++s.size;
                total += share;
            }
        }
        if (s.size == 0) // (a centre on the mesh's top or bottom face)
        {
            s.cell[0] = cell_[i];
            s.weight[0] = total = 1.0;
            s.size = 1;
        }
        // (the part beyond the mesh's bottom or top goes to the cells inside it)
        for (int k = 0; k < s.size; ++k)
        {
            s.weight[k] /= total;
        }
    }
}

template <int D>
void GrainFlowExchange<D>::updateStencils(const dem::Particles<D>& p, std::size_t owned)
{
    bool same = stencilPosition_.size() == owned;
    for (std::size_t i = 0; same && i < owned; ++i)
    {
        same = p.position[i] == stencilPosition_[i] && p.radius[i] == stencilRadius_[i];
    }
    if (same)
    {
        return;
    }
    locateAll(p, owned);
    buildStencils(p, owned);
    stencilPosition_.assign(p.position.begin(), p.position.begin() + owned);
    stencilRadius_.assign(p.radius.begin(), p.radius.begin() + owned);
}

template <int D>
double GrainFlowExchange<D>::mapSolids(const dem::Particles<D>& p, std::size_t owned)
{
    updateStencils(p, owned);
    Foam::scalarField solid(flow_.mesh().nCells(), 0.0);
    for (std::size_t i = 0; i < owned; ++i)
    {
        const double volume = dem::Particles<D>::sphereMass(p.radius[i], 1.0);
        const Stencil& s = stencil_[i];
        for (int k = 0; k < s.size; ++k)
        {
            solid[s.cell[k]] += volume * s.weight[k];
        }
    }
    kernel_->smooth(solid);
    // A cell's solid fraction beyond the densest packing of spheres is an artefact of the
    // mapping (soft grains overlapping in an impact, a row of grains inside one layer of cells):
    // the flow and the drag laws see it bounded there, as CFD-DEM codes bound their void fraction
    // (the caller reports the largest before the bound, and refuses one above 1 at the start).
    const double largest = Foam::gMax(solid);
    Foam::volScalarField& alpha = flow_.fluidFraction();
    alpha.primitiveFieldRef() = 1.0 - Foam::min(solid, densestPacking);
    alpha.correctBoundaryConditions();
    return largest;
}

template <int D> Foam::point GrainFlowExchange<D>::meshPoint(const dem::Vec<D>& x) const
{
    const dem::Vec<D> w = box_.wrap(x);
    const Foam::boundBox& bounds = flow_.mesh().bounds();
    // Inside the channel by a hair, so that a centre on (or beyond) a face finds its cell.
    const double margin = 1e-9 * flow_.height();
    const double y =
        std::min(std::max(w[dem::verticalAxis], flow_.bottom() + margin), flow_.top() - margin);
    const double z = D == 3 ? bounds.min().z() + w[dem::spanwiseAxis] : midDepth_;
    return Foam::point(bounds.min().x() + w[0], y, z);
}

template <int D> Foam::label GrainFlowExchange<D>::locate(std::size_t grain, const Foam::point& x)
{
    const Foam::fvMesh& mesh = flow_.mesh();
    Foam::label& cell = cell_[grain];
    if (cell >= 0)
    {
        if (mesh.pointInCell(x, cell, Foam::polyMesh::FACE_PLANES))
        {
            return cell;
        }
        for (Foam::label next : mesh.cellCells()[cell])
        {
            if (mesh.pointInCell(x, next, Foam::polyMesh::FACE_PLANES))
            {
                return cell = next;
            }
        }
    }
    cell = search_.findCell(x, -1, true);
    if (cell < 0)
    {
        // A point on a face shared by two cells of the octree's boxes: the nearest cell holds it.
        cell = search_.findNearestCell(x, -1, true);
    }
    return cell;
}

template <int D> void GrainFlowExchange<D>::renumber(const std::vector<std::size_t>& order)
{
    // (a grain that had no cell yet is located afresh)
    std::vector<Foam::label> cells(order.size(), -1);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        if (order[k] < cell_.size())
        {
            cells[k] = cell_[order[k]];
        }
    }
    cell_.swap(cells);
    const std::size_t built = stencilPosition_.size();
    const bool covered =
        stencil_.size() == built &&
        std::all_of(order.begin(), order.end(), [built](std::size_t old) { return old < built; });
    if (!covered)
    {
        stencilPosition_.clear(); // (built again at the next use)
        return;
    }
    dem::reorder(stencil_, order);
    dem::reorder(stencilPosition_, order);
    dem::reorder(stencilRadius_, order);
}

template <int D> void GrainFlowExchange<D>::locateAll(const dem::Particles<D>& p, std::size_t owned)
{
    cell_.resize(owned, -1);
    for (std::size_t i = 0; i < owned; ++i)
    {
        locate(i, meshPoint(p.position[i]));
    }
}

template <int D> Foam::scalarField GrainFlowExchange<D>::turbulenceField(const char* name) const
{
    const Foam::objectRegistry& registry = flow_.mesh();
    if (!registry.foundObject<Foam::volScalarField>(name))
    {
        FatalErrorInFunction << "wind/turbulence kEpsilon takes the gusts' statistics from the "
                                "flow's k and epsilon, and the flow has no field '"
                             << name
                             << "': constant/turbulenceProperties must select a k-epsilon model "
                                "(kEpsilon, or canopyKEpsilon in the porous bed)"
                             << Foam::exit(Foam::FatalError);
    }
    return registry.lookupObject<Foam::volScalarField>(name).primitiveField();
}

template <int D> void GrainFlowExchange<D>::interpolate(dem::Particles<D>& p, std::size_t owned)
{
    const Foam::volVectorField& U = flow_.U();
    if (porous())
    {
        // The filtered velocity: the cells' velocities averaged by the kernel, then over the
        // grain's stencil. Reading is the transpose of spreading (the kernel is symmetric), so
        // the flow's drag on its cell velocities, sum_c K_c U_c V_c with K spread by the stencils
        // and the kernel, equals sum_i K_i (filtered U)_i.
        updateStencils(p, owned);
        Foam::vectorField filtered(U.primitiveField() * flow_.mesh().V().field());
        kernel_->smooth(filtered);
        Foam::scalarField shear;
        if (shear_)
        {
            // (grad U)_yx = du_x/dy, filtered as the velocity
            shear = Foam::fvc::grad(U)().primitiveField().component(Foam::tensor::YX) *
                    flow_.mesh().V().field();
            kernel_->smooth(shear);
        }
        Foam::scalarField tke, dissipation;
        if (turbulence_)
        {
            // k and epsilon, filtered as the velocity
            tke = turbulenceField("k") * flow_.mesh().V().field();
            dissipation = turbulenceField("epsilon") * flow_.mesh().V().field();
            kernel_->smooth(tke);
            kernel_->smooth(dissipation);
        }
        const Foam::scalarField& alpha = flow_.fluidFraction();
        for (std::size_t i = 0; i < owned; ++i)
        {
            const Stencil& s = stencil_[i];
            Foam::vector v = Foam::Zero;
            double solid = 0.0, g = 0.0, k = 0.0, e = 0.0;
            for (int c = 0; c < s.size; ++c)
            {
                v += s.weight[c] * filtered[s.cell[c]];
                solid += s.weight[c] * (1.0 - alpha[s.cell[c]]);
                g += shear_ ? s.weight[c] * shear[s.cell[c]] : 0.0;
                if (turbulence_)
                {
                    k += s.weight[c] * tke[s.cell[c]];
                    e += s.weight[c] * dissipation[s.cell[c]];
                }
            }
            if (shear_)
            {
                p.fluidShear[i] = g;
            }
            if (turbulence_)
            {
                p.fluidTke[i] = k;
                p.fluidDissipation[i] = e;
            }
            for (int a = 0; a < D; ++a)
            {
                p.fluidVelocity[i][a] = v[a];
            }
            p.solidFraction[i] = solid;
            p.exposure[i] = s.size > 0 ? 1.0 : 0.0;
        }
        return;
    }
    locateAll(p, owned);
    // (the cell-point interpolation builds the point values of U: the wall bed's only)
    const Foam::interpolationCellPoint<Foam::vector> cellPoint(U);
    const Foam::volVectorField& centres = flow_.mesh().C();
    const double y0 = flow_.bottom();
    std::unique_ptr<Foam::volTensorField> gradU;
    std::unique_ptr<Foam::interpolationCellPoint<Foam::tensor>> gradAt;
    if (shear_)
    {
        gradU = std::make_unique<Foam::volTensorField>(Foam::fvc::grad(U));
        gradAt = std::make_unique<Foam::interpolationCellPoint<Foam::tensor>>(*gradU);
    }
    Foam::scalarField tke, dissipation;
    if (turbulence_)
    {
        tke = turbulenceField("k");
        dissipation = turbulenceField("epsilon");
    }
    for (std::size_t i = 0; i < owned; ++i)
    {
        const Foam::label cell = cell_[i];
        const double height = p.position[i][dem::verticalAxis] - y0;
        if (turbulence_)
        {
            // the grain's cell's (still air below the bed wall)
            p.fluidTke[i] = height > 0.0 ? tke[cell] : 0.0;
            p.fluidDissipation[i] = height > 0.0 ? dissipation[cell] : 0.0;
        }
        Foam::vector v = Foam::Zero;
        double shear = 0.0;
        if (height <= 0.0)
        {
            v = Foam::Zero; // below the bed wall: inside the bed, still air
        }
        else if (wallCell_[cell])
        {
            const double centre = centres[cell].y() - y0;
            const double ln = std::log((centre + z0_) / z0_);
            v = U[cell] * (std::log((height + z0_) / z0_) / ln);
            shear = U[cell].x() / ((height + z0_) * ln); // (the same log law's slope)
        }
        else
        {
            v = cellPoint.interpolate(meshPoint(p.position[i]), cell);
            if (shear_)
            {
                shear = gradAt->interpolate(meshPoint(p.position[i]), cell).yx();
            }
        }
        if (shear_)
        {
            p.fluidShear[i] = shear;
        }
        for (int a = 0; a < D; ++a)
        {
            p.fluidVelocity[i][a] = v[a];
        }
    }
}

template <int D>
MomentumBalance GrainFlowExchange<D>::deposit(const dem::Particles<D>& p, std::size_t owned,
                                              double fluidDensity, double dt)
{
    cell_.resize(owned, -1);
    const std::vector<dem::Vec<D>>& impulse = p.dragImpulse;
    Foam::vectorField& s = flow_.source().primitiveFieldRef();
    s = Foam::Zero;
    MomentumBalance b;
    for (std::size_t i = 0; i < owned; ++i)
    {
        if (impulse[i].squaredNorm() == 0.0)
        {
            continue;
        }
        const Foam::label cell = locate(i, meshPoint(p.position[i]));
        Foam::vector j = Foam::Zero;
        for (int a = 0; a < D; ++a)
        {
            j[a] = impulse[i][a];
        }
        s[cell] -= j; // summed impulses first, scaled per cell below
        b.grains += j.x();
        b.magnitude += Foam::mag(j);
    }
    const Foam::scalarField& volume = flow_.mesh().V();
    forAll(s, cell)
    {
        if (s[cell] != Foam::vector::zero)
        {
            s[cell] /= fluidDensity * volume[cell] * dt;
            b.fluid += s[cell].x() * fluidDensity * volume[cell] * dt;
        }
    }
    flow_.source().correctBoundaryConditions();
    return b;
}

template <int D>
MomentumBalance GrainFlowExchange<D>::spreadPorous(const dem::Particles<D>& p, std::size_t owned,
                                                   double fluidDensity, double dt,
                                                   const std::vector<double>& rate)
{
    const Foam::label cells = flow_.mesh().nCells();
    // sum of K_i u_i, with u_i the velocity that gives grain i's drag impulse J_i of the step at
    // the flow's velocity v_i at its centre: K_i (v_i - u_i) dt = J_i
    Foam::vectorField momentum(cells, Foam::Zero);
    Foam::scalarField coefficient(cells, 0.0); // sum of K_i
    MomentumBalance b;
    updateStencils(p, owned); // (the grains' positions at the step's end)
    for (std::size_t i = 0; i < owned; ++i)
    {
        const Stencil& s = stencil_[i];
        if (s.size == 0)
        {
            continue; // (outside the mesh: no drag, exposure 0)
        }
        Foam::vector v = Foam::Zero, j = Foam::Zero;
        for (int a = 0; a < D; ++a)
        {
            v[a] = p.fluidVelocity[i][a];
            j[a] = p.dragImpulse[i][a];
        }
        for (int k = 0; k < s.size; ++k)
        {
            momentum[s.cell[k]] += s.weight[k] * (rate[i] * v - j / dt);
            coefficient[s.cell[k]] += s.weight[k] * rate[i];
        }
        b.grains += j.x();
        b.magnitude += Foam::mag(j);
    }
    kernel_->smooth(momentum);
    kernel_->smooth(coefficient);
    // [m/s^2] and [1/s]: per unit volume and fluid density, as the flow's equations are written
    flow_.source().primitiveFieldRef() = momentum / fluidDensity;
    flow_.dragCoefficient().primitiveFieldRef() = coefficient / fluidDensity;
    flow_.source().correctBoundaryConditions();
    flow_.dragCoefficient().correctBoundaryConditions();
    return b; // (b.fluid: what the flow feels, after its step; SolvedWind::logMomentum)
}

template class GrainFlowExchange<2>;
template class GrainFlowExchange<3>;

} // namespace entrain
