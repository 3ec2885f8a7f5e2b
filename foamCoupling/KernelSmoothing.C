// The smoothing kernel of the porous bed: one implicit diffusion step, totals restored
// (KernelSmoothing.H).
#include "KernelSmoothing.H"

#include "fvm.H"
#include "zeroGradientFvPatchFields.H"

namespace entrain
{

KernelSmoothing::KernelSmoothing(const Foam::fvMesh& mesh, double width, double height)
    : mesh_(mesh), width_(width), height_(height < 0 ? width : height)
{
    // The kernel's solves need no entry in the case's fvSolution: conjugate gradients to a
    // tolerance well below what the totals are restored to.
    solver_.add("solver", "PCG");
    solver_.add("preconditioner", "DIC");
    solver_.add("tolerance", 1e-13);
    solver_.add("relTol", 0.0);
    solver_.add("maxIter", 1000);
}

template <class Type> void KernelSmoothing::smoothField(Foam::Field<Type>& values) const
{
    using namespace Foam;
    using Field = GeometricField<Type, fvPatchField, volMesh>;
    const scalarField& volume = mesh_.V();
    const Type total = gSum(values);
    // The cell of the largest deposit, where the solver's residual goes back.
    label largest = -1;
    scalar largestSize = -1;
    forAll(values, cell)
    {
        if (mag(values[cell]) > largestSize)
        {
            largestSize = mag(values[cell]);
            largest = cell;
        }
    }
    // (the name is the solver's record in the mesh's solverPerformance data: one per type)
    Field phi(IOobject(word("kernel") + pTraits<Type>::typeName, mesh_.time().timeName(), mesh_,
                       IOobject::NO_READ, IOobject::NO_WRITE, false),
              mesh_, dimensioned<Type>("zero", dimless, Zero),
              zeroGradientFvPatchField<Type>::typeName);
    phi.primitiveFieldRef() = values / volume;
    phi.correctBoundaryConditions();
    if (width_ > 0 || height_ > 0)
    {
        const Field phi0("phi0", phi);
        const double along = 0.5 * width_ * width_, across = 0.5 * height_ * height_;
        const dimensionedSymmTensor diffusivity("D", dimArea,
                                                symmTensor(along, 0, 0, across, 0, along));
        fvMatrix<Type> kernel(fvm::Sp(dimensionedScalar("one", dimless, 1.0), phi) -
                                  fvm::laplacian(diffusivity, phi) ==
                              phi0);
        // Quietly: the flow's own solves are what a user reads in the log.
        const int debug = SolverPerformance<Type>::debug;
        SolverPerformance<Type>::debug = 0;
        kernel.solve(solver_);
        SolverPerformance<Type>::debug = debug;
    }
    values = phi.primitiveField();
    const Type missing = total - gSum(values * volume);
    if (Pstream::master() && largest >= 0)
    {
        values[largest] += missing / volume[largest];
    }
}

void KernelSmoothing::smooth(Foam::scalarField& values) const
{
    smoothField(values);
}

void KernelSmoothing::smooth(Foam::vectorField& values) const
{
    smoothField(values);
}

} // namespace entrain
