// The drag-partition factor of the prescribed wind (DragPartition.H).
#include "models/profile/DragPartition.H"

#include "Error.H"

#include <cmath>
#include <sstream>

namespace dem
{

DragPartition DragPartition::read(const Coefficients& c)
{
    DragPartition p;
    p.grainShare_ = c.numberOr("grainShare", 1.0);
    if (!(p.grainShare_ > 0.0 && p.grainShare_ <= 1.0))
    {
        std::ostringstream msg;
        msg << "must lie in (0, 1] (the share of the stress rho u*^2 that the exposed bed grains "
               "carry; 1 when the grains are the only roughness), got "
            << p.grainShare_;
        throw InputError(c.path("grainShare"), msg.str());
    }
    return p;
}

PartitionSolution DragPartition::solve(const std::function<double(double)>& drag, double target)
{
    PartitionSolution r;
    r.target = target;
    auto evaluate = [&](double s)
    {
        ++r.evaluations;
        return drag(s);
    };
    r.logLawDrag = evaluate(1.0);
    r.drag = r.logLawDrag;
    if (!(r.logLawDrag > target) || !(target > 0.0))
    {
        return r; // the log law carries no more than the air gives (or there is no wind): s = 1
    }
    constexpr double tolerance = 1e-14;
    // The bracket [lo, hi] with drag(lo) < target < drag(hi), in x = ln s, y = ln(drag / target).
    double hi = 0.0, yHi = std::log(r.logLawDrag / target);
    double sLo = target / r.logLawDrag, lo = std::log(sLo), dragLo = evaluate(sLo);
    while (!(dragLo < target)) // (only for a correction that decreases somewhere)
    {
        if (std::abs(dragLo - target) <= tolerance * target)
        {
            r.factor = sLo;
            r.drag = dragLo;
            return r;
        }
        hi = lo;
        yHi = std::log(dragLo / target);
        sLo *= 0.5;
        lo = std::log(sLo);
        dragLo = evaluate(sLo);
    }
    double yLo = dragLo > 0.0 ? std::log(dragLo / target) : -745.0; // (ln of the least double)
    double bestS = sLo, bestDrag = dragLo;
    int side = 0; // which end moved last: -1 lo, +1 hi (Illinois: halve the other end's y)
    for (int k = 0; k < 200 && hi - lo > tolerance; ++k)
    {
        double x = hi - yHi * (hi - lo) / (yHi - yLo);
        if (!(x > lo && x < hi))
        {
            x = 0.5 * (lo + hi);
        }
        const double s = std::exp(x);
        const double f = evaluate(s);
        if (std::abs(f - target) < std::abs(bestDrag - target))
        {
            bestS = s;
            bestDrag = f;
        }
        if (std::abs(f - target) <= tolerance * target)
        {
            break;
        }
        const double y = f > 0.0 ? std::log(f / target) : -745.0;
        if (f < target)
        {
            lo = x;
            yLo = y;
            if (side == -1)
            {
                yHi *= 0.5;
            }
            side = -1;
        }
        else
        {
            hi = x;
            yHi = y;
            if (side == +1)
            {
                yLo *= 0.5;
            }
            side = +1;
        }
    }
    // (the upper end s = 1 is the log law's own drag, above the target: never the best)
    r.factor = bestS;
    r.drag = bestDrag;
    return r;
}

} // namespace dem
