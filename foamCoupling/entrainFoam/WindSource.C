// The wind sources by name (coupling/mode) and the prescribed wind's time step.
#include "WindSource.H"

#include "SolvedWind.H"
#include "TextOutput.H"

namespace entrain
{

template <int D> void PrescribedWind<D>::setTimeStep(dem::Simulation<D>& sim, double limit)
{
    sim.setTimeStep(s_.numerics.timeStepFactor * limit);
    if (!restart_)
    {
        sim.setTime(0.0, 0); // the wind starts at t = 0
    }
    Foam::Info << "Wind: log law, u* = " << s_.wind.uStar
               << " m/s, z0 = " << format(s_.roughnessLength()).c_str() << " m; DEM step "
               << format(sim.timeStep()).c_str() << " s (" << s_.numerics.timeStepFactor
               << " of the stable limit " << format(limit).c_str() << " s, stiffness scale "
               << s_.numerics.stiffnessScale << ")" << Foam::endl;
}

template <int D>
std::unique_ptr<WindSource<D>> makeWindSource(const CaseSettings& s, const std::string& caseDir,
                                              Foam::Time& runTime, bool spinUpOnly)
{
    // One line per source: coupling/mode's names are CouplingMode's (CaseSettings.H).
    switch (s.coupling.mode)
    {
    case CouplingMode::prescribed:
        return std::make_unique<PrescribedWind<D>>(s);
    case CouplingMode::oneWay:
    case CouplingMode::twoWay:
        return std::make_unique<SolvedWind<D>>(s, caseDir, runTime, spinUpOnly);
    }
    return nullptr; // not reached: the dictionary layer accepts the modes above only
}

template class PrescribedWind<2>;
template class PrescribedWind<3>;
template std::unique_ptr<WindSource<2>> makeWindSource<2>(const CaseSettings&, const std::string&,
                                                          Foam::Time&, bool);
template std::unique_ptr<WindSource<3>> makeWindSource<3>(const CaseSettings&, const std::string&,
                                                          Foam::Time&, bool);

} // namespace entrain
