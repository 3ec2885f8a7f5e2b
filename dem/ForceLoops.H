// The force loops of the engine (pairs, walls, bonds), one instance per contact and bond law:
// Simulation dispatches to them once per loop with the selected law's concrete type, so the law
// is inlined into the loop (no virtual call per contact). The arithmetic of each contact is the
// law's (models/); here are the geometry and the bookkeeping of the neighbour list, the wall
// springs, the sleeping grains and the broken bonds. Included by the engine's sources only.
#pragma once

#include "PlainVec.H"
#include "Simulation.H"

#include <cmath>

namespace dem
{

// The columns of a block of contacts in the flat kernels (pairForcesFlat, wallForcesFlat):
// component a of column c of contact b at (c + a) * Stride + b.
namespace columns
{
template <int Stride, int D> PlainVec<D> load(const double* col, int c, int b)
{
    PlainVec<D> u;
    for (int a = 0; a < D; ++a)
    {
        u.c[a] = col[(c + a) * Stride + b];
    }
    return u;
}
template <int Stride, int D> typename PlainSpace<D>::Spin loadSpin(const double* col, int c, int b)
{
    if constexpr (D == 3)
    {
        return load<Stride, 3>(col, c, b);
    }
    else
    {
        return col[c * Stride + b];
    }
}
// The law's results of one contact: its spring, its force and n x ft.
template <int Stride, int D>
void storeResult(double* col, int cSpring, int cForce, int cMoment, int b,
                 const PlainVec<D>& spring, const PlainVec<D>& force,
                 const typename PlainSpace<D>::Spin& moment)
{
    for (int a = 0; a < D; ++a)
    {
        col[(cSpring + a) * Stride + b] = spring.c[a];
        col[(cForce + a) * Stride + b] = force.c[a];
    }
    if constexpr (D == 3)
    {
        for (int a = 0; a < 3; ++a)
        {
            col[(cMoment + a) * Stride + b] = moment.c[a];
        }
    }
    else
    {
        col[cMoment * Stride + b] = moment;
    }
}
} // namespace columns

template <int D>
template <class Law, bool Sleeping, bool Ledger>
void Simulation<D>::pairForces(const Law& law, double historyDt)
{
    auto& p = particles_;
    auto& list = list_;
    const int n = static_cast<int>(p.size());
    const double dt = historyDt;

    const VecD* x = p.position.data();
    const VecD* v = p.velocity.data();
    const SpinD* w = p.angularVelocity.data();
    const double* r = p.radius.data();
    VecD* f = p.force.data();
    SpinD* t = p.torque.data();
    const std::uint8_t* asleep = asleep_.data();
    std::uint8_t* wake = wakeRequest_.data();
    const double wakeSpeed2 = settings_.sleeping.speed * settings_.sleeping.speed;
    [[maybe_unused]] double dissipated = 0.0; // (the ledger)

    // Sleeping: only the rows that hold a pair with an awake grain.
    const int rows = Sleeping ? static_cast<int>(activeRows_.size()) : n;
    for (int row = 0; row < rows; ++row)
    {
        const int i = Sleeping ? activeRows_[row] : row;
        const int begin = list.offset[i], end = list.offset[i + 1];
        if (begin == end)
        {
            continue;
        }
        [[maybe_unused]] const bool iAsleep = Sleeping && asleep[i];
        const VecD xi = x[i];
        const VecD vi = v[i];
        const SpinD wi = w[i];
        const double ri = r[i];
        VecD fi = VecD::Zero();
        SpinD ti = Space<D>::zeroSpin();
        for (int k = begin; k < end; ++k)
        {
            const int j = list.partner[k];
            if constexpr (Sleeping)
            {
                if (iAsleep && asleep[j])
                {
                    continue; // both at rest: a constant load, kept in restForce_
                }
            }
            const VecD d = xi - x[j] - list.shift[list.image[k]];
            const double reach = ri + r[j];
            const double d2 = d.squaredNorm();
            if (d2 >= reach * reach)
            {
                if ((list.shear[k].array() != 0.0).any())
                {
                    if constexpr (Ledger)
                    {
                        // the energy the spring held as the contact opened is lost with it
                        dissipated += law.elasticEnergy(0.0, list.shear[k]);
                    }
                    list.shear[k].setZero();
                }
                continue;
            }
            if constexpr (Sleeping)
            {
                // A touching awake grain faster than the sleeping speed wakes its partner.
                if (iAsleep && v[j].squaredNorm() > wakeSpeed2)
                {
                    wake[i] = 1;
                }
                else if (asleep[j] && vi.squaredNorm() > wakeSpeed2)
                {
                    wake[j] = 1;
                }
            }
            const double inverseDistance = 1.0 / std::sqrt(d2);
            const VecD nrm = d * inverseDistance; // from j to i
            const double overlap = reach - d2 * inverseDistance;
            const double sqrtMass = list.sqrtEffectiveMass[k];

            const SpinD armSpin = ri * wi + r[j] * w[j];
            const VecD vRel = vi - v[j] - Space<D>::spinCross(armSpin, nrm);
            const double vn = vRel.dot(nrm);
            const VecD vt = vRel - vn * nrm;

            VecD ft;
            double fn;
            if constexpr (Ledger)
            {
                double loss;
                fn = law.forceDissipating(overlap, sqrtMass, -vn, nrm, vt, list.shear[k], dt, ft,
                                          loss);
                dissipated += loss;
            }
            else
            {
                fn = law.force(overlap, sqrtMass, -vn, nrm, vt, list.shear[k], dt, ft);
            }
            const VecD fc = fn * nrm + ft;
            fi += fc;
            f[j] -= fc;
            const SpinD nxf = Space<D>::cross(nrm, ft);
            ti -= ri * nxf;
            t[j] -= r[j] * nxf;
        }
        f[i] += fi;
        t[i] += ti;
    }
    if constexpr (Ledger)
    {
        ledger_.contacts += dissipated;
    }
}

// The common case (no sleeping grains, no energy ledger): the pairs in blocks that fit the
// core's cache, each in three passes, so that the law runs on contiguous columns of plain doubles
// (PlainVec.H) that the compiler turns into SIMD lanes of contacts:
//   gather   for each pair, from its grains, the centre-to-centre vector; a pair in contact joins
//            the block's contacts with its relative velocity, arm-weighted spin, reach and spring
//            (a pair out of contact forgets its spring);
//   law      the contact law on every contact of the block at once, with no dependence between
//            contacts: it reads and writes the columns only (no index, no gather);
//   scatter  the contacts' forces and moments added to their grains, and the springs back into
//            the list, in the order of pairForces (a row's sum is added to its grain when the
//            row ends), so the two give the same bits (tests/dem/TestFlatKernel.C).
template <int D>
template <class Law>
void Simulation<D>::pairForcesFlat(const Law& law, double historyDt)
{
    static_assert(sizeof(VecD) == D * sizeof(double), "grain vectors are D packed doubles");
    using PV = PlainVec<D>;
    using PS = PlainSpace<D>;
    constexpr int S = PS::spinSize;
    static_assert(sizeof(SpinD) == S * sizeof(double), "spins are packed doubles");
    updateNearPairs(); // no other pair of the list can touch
    auto& p = particles_;
    auto& list = list_;
    const int pairs = static_cast<int>(nearPairs_.size());
    const int* near = nearPairs_.data();
    const bool all = nearPairsAreAll_;
    // The columns of a block: distance (D), relative velocity (D), arm spin (S), reach, the pair's
    // sqrt(m_eff), spring (D, in and out), force (D), n x ft (S); 256 contacts of them (3D: 41 kB)
    // stay in the cache.
    constexpr int block = 256;
    // Columns a little longer than the block: at 2 kB apart, loads and stores of the same contact
    // in different columns would alias in the core's 4 kB store-forwarding check.
    constexpr int stride = block + 8;
    enum : int
    {
        cD = 0,
        cV = cD + D,
        cW = cV + D,
        cReach = cW + S,
        cMass = cReach + 1,
        cSpring = cMass + 1,
        cForce = cSpring + D,
        cMoment = cForce + D,
        columns = cMoment + S
    };
    pairColumns_.resize(static_cast<std::size_t>(stride) * columns);
    contactPairs_.resize(block);
    double* __restrict col = pairColumns_.data();
    int* contact = contactPairs_.data();

    const double* x = reinterpret_cast<const double*>(p.position.data());
    const double* v = reinterpret_cast<const double*>(p.velocity.data());
    const double* w = reinterpret_cast<const double*>(p.angularVelocity.data());
    const double* r = p.radius.data();
    const double* shift = reinterpret_cast<const double*>(list.shift.data());
    const std::uint8_t* image = list.image.data();
    const int* row = list.row.data();
    const int* partner = list.partner.data();
    const double* sqrtMass = list.sqrtEffectiveMass.data();
    double* shear = reinterpret_cast<double*>(list.shear.data());
    double* f = reinterpret_cast<double*>(p.force.data());
    double* t = reinterpret_cast<double*>(p.torque.data());
    // A copy of the law, so that the loop's stores cannot alias its coefficients (with a
    // reference the compiler does not vectorise the loop).
    const Law lanes = law;
    const double dt = historyDt;

    // The row being summed (scatter): its grain and its force and moment so far.
    int rowGrain = -1;
    double fi[D] = {}, ti[S] = {};

    for (int first = 0; first < pairs; first += block)
    {
        const int last = std::min(first + block, pairs);
        // gather (the whole list's pairs, or the near ones: an instance for each)
        const auto gather = [&](auto wholeList)
        {
            int contacts = 0;
            for (int q = first; q < last; ++q)
            {
                const int k = decltype(wholeList)::value ? q : near[q], i = row[k], j = partner[k];
                const double* sh = shift + D * image[k];
                double d[D];
                for (int a = 0; a < D; ++a)
                {
                    d[a] = x[D * i + a] - x[D * j + a] - sh[a];
                }
                double d2 = d[0] * d[0];
                for (int a = 1; a < D; ++a)
                {
                    d2 += d[a] * d[a];
                }
                const double reach = r[i] + r[j];
                double* spring = shear + D * k;
                if (d2 >= reach * reach)
                {
                    for (int a = 0; a < D; ++a)
                    {
                        spring[a] = 0.0; // an open contact forgets its spring
                    }
                    continue;
                }
                const int b = contacts++;
                contact[b] = k;
                for (int a = 0; a < D; ++a)
                {
                    col[(cD + a) * stride + b] = d[a];
                    col[(cV + a) * stride + b] = v[D * i + a] - v[D * j + a];
                    col[(cSpring + a) * stride + b] = spring[a];
                }
                for (int a = 0; a < S; ++a)
                {
                    col[(cW + a) * stride + b] = r[i] * w[S * i + a] + r[j] * w[S * j + a];
                }
                col[cReach * stride + b] = reach;
                col[cMass * stride + b] = sqrtMass[k];
            }
            return contacts;
        };
        const int contacts = all ? gather(std::true_type{}) : gather(std::false_type{});

        // law
        const auto load = [col](int c, int b) { return columns::load<stride, D>(col, c, b); };
#pragma GCC ivdep
        for (int b = 0; b < contacts; ++b)
        {
            const PV d = load(cD, b);
            const double d2 = d.squaredNorm();
            const double inverseDistance = 1.0 / std::sqrt(d2);
            const PV nrm = d * inverseDistance; // from j to i
            const double overlap = col[cReach * stride + b] - d2 * inverseDistance;
            const auto arm = columns::loadSpin<stride, D>(col, cW, b);
            const PV vRel = load(cV, b) - PS::spinCross(arm, nrm);
            const double vn = vRel.dot(nrm);
            const PV vt = vRel - vn * nrm;
            PV spring = load(cSpring, b);
            PV ft;
            const double fn =
                lanes.force(overlap, col[cMass * stride + b], -vn, nrm, vt, spring, dt, ft);
            const PV fc = fn * nrm + ft;
            const auto nxf = PS::cross(nrm, ft);
            columns::storeResult<stride, D>(col, cSpring, cForce, cMoment, b, spring, fc, nxf);
        }

        // scatter (component by component on plain doubles: the row's sums stay in registers)
        for (int b = 0; b < contacts; ++b)
        {
            const int k = contact[b], i = row[k], j = partner[k];
            if (i != rowGrain)
            {
                if (rowGrain >= 0)
                {
                    for (int a = 0; a < D; ++a)
                    {
                        f[D * rowGrain + a] += fi[a];
                    }
                    for (int a = 0; a < S; ++a)
                    {
                        t[S * rowGrain + a] += ti[a];
                    }
                }
                rowGrain = i;
                for (int a = 0; a < D; ++a)
                {
                    fi[a] = 0.0;
                }
                for (int a = 0; a < S; ++a)
                {
                    ti[a] = 0.0;
                }
            }
            for (int a = 0; a < D; ++a)
            {
                const double fc = col[(cForce + a) * stride + b];
                shear[D * k + a] = col[(cSpring + a) * stride + b];
                fi[a] += fc;
                f[D * j + a] -= fc;
            }
            for (int a = 0; a < S; ++a)
            {
                const double nxf = col[(cMoment + a) * stride + b];
                ti[a] -= r[i] * nxf;
                t[S * j + a] -= r[j] * nxf;
            }
        }
    }
    if (rowGrain >= 0)
    {
        for (int a = 0; a < D; ++a)
        {
            f[D * rowGrain + a] += fi[a];
        }
        for (int a = 0; a < S; ++a)
        {
            t[S * rowGrain + a] += ti[a];
        }
    }
}

template <int D>
template <class Law>
void Simulation<D>::wallContact(const Law& law, int i, int wall, const VecD& velocity,
                                const SpinD& spin, VecD& shear, double historyDt, VecD& force,
                                SpinD& torque, double* dissipated) const
{
    const auto& p = particles_;
    const double y = p.position[i][verticalAxis];
    const double ri = p.radius[i];
    const double overlap = wall == 0 ? ri - y : ri - (box_.length[verticalAxis] - y);
    force = VecD::Zero();
    torque = Space<D>::zeroSpin();
    if (overlap <= 0.0)
    {
        shear.setZero();
        return;
    }
    VecD nrm = VecD::Zero(); // from the wall into the box
    nrm[verticalAxis] = wall == 0 ? 1.0 : -1.0;
    const double sqrtMass = std::sqrt(p.mass[i]); // the wall does not move
    const VecD vRel = velocity - Space<D>::spinCross(ri * spin, nrm);
    const double vn = vRel.dot(nrm);
    const VecD vt = vRel - vn * nrm;
    VecD ft;
    const double fn = dissipated ? law.forceDissipating(overlap, sqrtMass, -vn, nrm, vt, shear,
                                                        historyDt, ft, *dissipated)
                                 : law.force(overlap, sqrtMass, -vn, nrm, vt, shear, historyDt, ft);
    force = fn * nrm + ft;
    torque = -ri * Space<D>::cross(nrm, ft);
}

template <int D>
template <class Law>
void Simulation<D>::wallForces(const Law& law, double historyDt)
{
    auto& p = particles_;
    const int walls = box_.topWall ? 2 : 1;
    const bool anyAsleep = !sleepers_.empty();
    const double height = box_.length[verticalAxis];
    for (const int i : wallCandidates_)
    {
        if (anyAsleep && asleep_[i])
        {
            continue; // in restForce_
        }
        const double y = p.position[i][verticalAxis], ri = p.radius[i];
        for (int wall = 0; wall < walls; ++wall)
        {
            if ((wall == 0 ? ri - y : ri - (height - y)) <= 0.0) // the common case: no contact
            {
                if (ledgerOn_)
                {
                    ledger_.walls += law.elasticEnergy(0.0, wallShear_[wall][i]);
                }
                wallShear_[wall][i].setZero();
                continue;
            }
            VecD force;
            SpinD torque;
            double loss = 0.0;
            wallContact(law, i, wall, p.velocity[i], p.angularVelocity[i], wallShear_[wall][i],
                        historyDt, force, torque, ledgerOn_ ? &loss : nullptr);
            ledger_.walls += loss;
            p.force[i] += force;
            p.torque[i] += torque;
        }
    }
}

// The wall contacts of the common case (no sleeping grains, no energy ledger) in the three passes
// of pairForcesFlat, one wall after the other: gather the candidates that touch the wall (the
// others forget their spring), the law on the block's contacts at once, and the forces and
// moments added to the grains. A grain's force gets its bottom wall's force, then its top wall's,
// as in wallForces, so that the two give the same bits (tests/dem/TestFlatKernel.C).
template <int D>
template <class Law>
void Simulation<D>::wallForcesFlat(const Law& law, double historyDt)
{
    using PV = PlainVec<D>;
    using PS = PlainSpace<D>;
    constexpr int S = PS::spinSize;
    auto& p = particles_;
    constexpr int block = 256, stride = block + 8; // (as in pairForcesFlat)
    enum : int
    {
        cOverlap = 0,
        cMass = 1,
        cV = 2,
        cW = cV + D,
        cSpring = cW + S,
        cForce = cSpring + D,
        cMoment = cForce + D,
        columns = cMoment + S
    };
    pairColumns_.resize(std::max(pairColumns_.size(), static_cast<std::size_t>(stride) * columns));
    contactPairs_.resize(std::max(contactPairs_.size(), static_cast<std::size_t>(block)));
    double* __restrict col = pairColumns_.data();
    int* contact = contactPairs_.data();
    const double* x = reinterpret_cast<const double*>(p.position.data());
    const double* v = reinterpret_cast<const double*>(p.velocity.data());
    const double* w = reinterpret_cast<const double*>(p.angularVelocity.data());
    const double* r = p.radius.data();
    const double* mass = p.mass.data();
    double* f = reinterpret_cast<double*>(p.force.data());
    double* t = reinterpret_cast<double*>(p.torque.data());
    const Law lanes = law; // (a copy: see pairForcesFlat)
    const double dt = historyDt;
    const double height = box_.length[verticalAxis];
    const int walls = box_.topWall ? 2 : 1;
    const int candidates = static_cast<int>(wallCandidates_.size());
    for (int wall = 0; wall < walls; ++wall)
    {
        double* shear = reinterpret_cast<double*>(wallShear_[wall].data());
        PV nrm = PV::Zero(); // from the wall into the box
        nrm.c[verticalAxis] = wall == 0 ? 1.0 : -1.0;
        for (int first = 0; first < candidates; first += block)
        {
            const int last = std::min(first + block, candidates);
            // gather
            int contacts = 0;
            for (int c = first; c < last; ++c)
            {
                const int i = wallCandidates_[c];
                const double y = x[D * i + verticalAxis];
                const double overlap = wall == 0 ? r[i] - y : r[i] - (height - y);
                double* spring = shear + D * i;
                if (overlap <= 0.0) // the common case: no contact
                {
                    for (int a = 0; a < D; ++a)
                    {
                        spring[a] = 0.0;
                    }
                    continue;
                }
                const int b = contacts++;
                contact[b] = i;
                col[cOverlap * stride + b] = overlap;
                col[cMass * stride + b] = mass[i];
                for (int a = 0; a < D; ++a)
                {
                    col[(cV + a) * stride + b] = v[D * i + a];
                    col[(cSpring + a) * stride + b] = spring[a];
                }
                for (int a = 0; a < S; ++a)
                {
                    col[(cW + a) * stride + b] = r[i] * w[S * i + a];
                }
            }

            // law
            const auto load = [col](int c, int b) { return columns::load<stride, D>(col, c, b); };
#pragma GCC ivdep
            for (int b = 0; b < contacts; ++b)
            {
                const double sqrtMass = std::sqrt(col[cMass * stride + b]); // the wall is fixed
                const auto arm = columns::loadSpin<stride, D>(col, cW, b);
                const PV vRel = load(cV, b) - PS::spinCross(arm, nrm);
                const double vn = vRel.dot(nrm);
                const PV vt = vRel - vn * nrm;
                PV spring = load(cSpring, b);
                PV ft;
                const double fn =
                    lanes.force(col[cOverlap * stride + b], sqrtMass, -vn, nrm, vt, spring, dt, ft);
                const PV fc = fn * nrm + ft;
                const auto nxf = PS::cross(nrm, ft);
                columns::storeResult<stride, D>(col, cSpring, cForce, cMoment, b, spring, fc, nxf);
            }

            // scatter
            for (int b = 0; b < contacts; ++b)
            {
                const int i = contact[b];
                for (int a = 0; a < D; ++a)
                {
                    shear[D * i + a] = col[(cSpring + a) * stride + b];
                    f[D * i + a] += col[(cForce + a) * stride + b];
                }
                for (int a = 0; a < S; ++a)
                {
                    t[S * i + a] += -r[i] * col[(cMoment + a) * stride + b];
                }
            }
        }
    }
}

template <int D>
template <class Law>
void Simulation<D>::bondForces(const Law& law, double historyDt)
{
    auto& p = particles_;
    const bool anyAsleep = !sleepers_.empty();
    for (auto& b : bonds_)
    {
        if (b.broken)
        {
            continue;
        }
        const int i = b.i, j = b.j;
        if (anyAsleep && asleep_[i] && asleep_[j])
        {
            continue; // a bond between grains at rest carries a constant load (restForce_)
        }
        const double ri = p.radius[i], rj = p.radius[j];
        const VecD d = box_.minimumImage(p.position[i], p.position[j]);
        const VecD nrm = d.normalized(); // from j to i
        const SpinD armSpin = ri * p.angularVelocity[i] + rj * p.angularVelocity[j];
        const VecD vRel = p.velocity[i] - p.velocity[j] - Space<D>::spinCross(armSpin, nrm);
        const double vn = vRel.dot(nrm);
        const VecD vt = vRel - vn * nrm;
        const SpinD relativeSpin = p.angularVelocity[i] - p.angularVelocity[j];
        // (the ledger: what the bond holds as the step starts, released if it breaks in it)
        const double held = ledgerOn_ ? law.storedEnergy(b, ri, rj, nrm) : 0.0;
        if (!law.advance(b, ri, rj, nrm, vn, vt, relativeSpin, historyDt))
        {
            ledger_.bondsReleased += held;
            ++bondsBroken_;
            BondBreak<D> e;
            e.time = time_;
            e.i = p.id[i];
            e.j = p.id[j];
            e.failure = b.failure;
            e.position = p.position[j] + 0.5 * d;
            breaks_.push_back(e);
            if (anyAsleep) // the grains of a broken bond wake up
            {
                wakeGrain(i);
                wakeGrain(j);
            }
            continue;
        }
        const VecD f = b.normalForce * nrm + b.shearForce;
        p.force[i] += f;
        p.force[j] -= f;
        const SpinD nxf = Space<D>::cross(nrm, b.shearForce);
        p.torque[i] += -ri * nxf + b.moment;
        p.torque[j] += -rj * nxf - b.moment;
    }
}

} // namespace dem
