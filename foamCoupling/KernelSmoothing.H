// Grain -> mesh mapping with a smoothing kernel (the porous bed, docs/coupling.md): what the grains
// put into the cells that hold their centres (their volume, their drag impulse, their drag
// coefficient) is spread over the neighbouring cells, so that cells may be smaller than grains and
// the fields the flow sees are smooth.
//
// The kernel is one backward-Euler step of the diffusion equation d(phi)/d(tau) = laplacian(phi)
// over the pseudo-time T = b^2 / 2, solved on the flow's own mesh:
//     phi - T laplacian(phi) = phi0,     phi0 = (sum of the cell's deposits) / V_c
// Its Green's function (exp(-r/b)-like tails) has the variance 2T = b^2 along each direction of the
// mesh, b the kernel width (coupling/kernelWidth d). The boundaries are those of the mesh's
// patches: zero gradient on walls and the top (nothing leaves), cyclic across the periodic ones,
// processor patches between ranks (a kernel that crosses a rank's border is spread into the next
// rank's cells by the same linear solve), none across the empty front and back of a 2D mesh.
// Diffusion with zero-flux walls conserves the total; what the linear solver's tolerance leaves
// (1e-12 of it) is put back into the cell of the largest deposit on the master, so that the sum
// of phi V over all cells equals the sum of the deposits to round-off.
// Similar in purpose to SediFoam's diffusion-based averaging (Sun & Xiao 2016, Int. J.
// Multiphase Flow 89, 175-189), here as one implicit step with the totals restored.
#pragma once

#include "dictionary.H"
#include "fvMesh.H"
#include "volFields.H"

namespace entrain
{

class KernelSmoothing
{
public:
    // width [m]: b, the kernel's standard deviation along each direction; 0: no smoothing.
    KernelSmoothing(const Foam::fvMesh& mesh, double width);

    // In: the sums of the deposits per cell (extensive: m^3, N s, ...). Out: the smoothed density
    // per unit volume, whose integral equals the deposits' total to round-off (all ranks).
    void smooth(Foam::scalarField& values) const;
    void smooth(Foam::vectorField& values) const;

    double width() const { return width_; }

private:
    const Foam::fvMesh& mesh_;
    double width_;
    Foam::dictionary solver_;

    template <class Type> void smoothField(Foam::Field<Type>& values) const;
};

} // namespace entrain
