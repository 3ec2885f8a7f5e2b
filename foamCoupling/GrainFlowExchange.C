// Grain <-> flow exchange: cell search, velocity at the grains, the drag's reaction.
#include "GrainFlowExchange.H"

#include "interpolationCellPoint.H"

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
GrainFlowExchange<D>::GrainFlowExchange(WindFlow& flow, const dem::Box<D>& box, double kernelWidth,
                                        bool porous)
    : GrainFlowExchange(flow, box, 0.0)
{
    if (porous)
    {
        if (!flow.porous())
        {
            FatalErrorInFunction << "the porous bed's exchange needs the porous flow"
                                 << Foam::exit(Foam::FatalError);
        }
        kernel_ = std::make_unique<KernelSmoothing>(flow.mesh(), kernelWidth);
    }
}

template <int D>
double GrainFlowExchange<D>::mapSolids(const dem::Particles<D>& p, std::size_t owned)
{
    locateAll(p, owned);
    Foam::scalarField solid(flow_.mesh().nCells(), 0.0);
    for (std::size_t i = 0; i < owned; ++i)
    {
        if (insideMesh(p.position[i]))
        {
            solid[cell_[i]] += dem::Particles<D>::sphereMass(p.radius[i], 1.0); // its volume
        }
    }
    kernel_->smooth(solid);
    Foam::volScalarField& alpha = flow_.fluidFraction();
    alpha.primitiveFieldRef() = 1.0 - solid;
    alpha.correctBoundaryConditions();
    return Foam::gMax(solid);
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

template <int D> void GrainFlowExchange<D>::locateAll(const dem::Particles<D>& p, std::size_t owned)
{
    cell_.resize(owned, -1);
    for (std::size_t i = 0; i < owned; ++i)
    {
        locate(i, meshPoint(p.position[i]));
    }
}

template <int D> void GrainFlowExchange<D>::interpolate(dem::Particles<D>& p, std::size_t owned)
{
    locateAll(p, owned);
    const Foam::volVectorField& U = flow_.U();
    if (porous())
    {
        // The filtered velocity: the cells' velocities averaged by the kernel, read in the grain's
        // cell. The kernel is symmetric, so the flow's drag on its cell velocities,
        // sum_c K_c U_c V_c with K spread by the kernel, equals sum_i K_i (filtered U)_i.
        Foam::vectorField filtered(U.primitiveField() * flow_.mesh().V().field());
        kernel_->smooth(filtered);
        const Foam::scalarField& alpha = flow_.fluidFraction();
        for (std::size_t i = 0; i < owned; ++i)
        {
            const bool inside = insideMesh(p.position[i]);
            const Foam::vector v = inside ? filtered[cell_[i]] : Foam::vector::zero;
            for (int a = 0; a < D; ++a)
            {
                p.fluidVelocity[i][a] = v[a];
            }
            p.solidFraction[i] = inside ? 1.0 - alpha[cell_[i]] : 0.0;
            p.exposure[i] = inside ? 1.0 : 0.0;
        }
        return;
    }
    // (the cell-point interpolation builds the point values of U: the wall bed's only)
    const Foam::interpolationCellPoint<Foam::vector> cellPoint(U);
    const Foam::volVectorField& centres = flow_.mesh().C();
    const double y0 = flow_.bottom();
    for (std::size_t i = 0; i < owned; ++i)
    {
        const Foam::label cell = cell_[i];
        const double height = p.position[i][dem::verticalAxis] - y0;
        Foam::vector v = Foam::Zero;
        if (height <= 0.0)
        {
            v = Foam::Zero; // below the bed wall: inside the bed, still air
        }
        else if (wallCell_[cell])
        {
            const double centre = centres[cell].y() - y0;
            v = U[cell] * (std::log((height + z0_) / z0_) / std::log((centre + z0_) / z0_));
        }
        else
        {
            v = cellPoint.interpolate(meshPoint(p.position[i]), cell);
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
    cell_.resize(owned, -1);
    for (std::size_t i = 0; i < owned; ++i)
    {
        if (!insideMesh(p.position[i]))
        {
            continue; // (no drag: exposure 0)
        }
        const Foam::label cell = locate(i, meshPoint(p.position[i]));
        Foam::vector v = Foam::Zero, j = Foam::Zero;
        for (int a = 0; a < D; ++a)
        {
            v[a] = p.fluidVelocity[i][a];
            j[a] = p.dragImpulse[i][a];
        }
        momentum[cell] += rate[i] * v - j / dt;
        coefficient[cell] += rate[i];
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
