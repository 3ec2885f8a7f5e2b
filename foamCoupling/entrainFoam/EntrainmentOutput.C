// CSV and JSON of the take-off events of one run.
#include "EntrainmentOutput.H"

#include "TextOutput.H"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace entrain
{

namespace
{
std::string number(double v)
{
    return jsonNumber(v);
}
} // namespace

template <int D>
void writeTakeoffCsv(const std::string& path, const std::vector<dem::TakeoffEvent<D>>& events)
{
    std::ostringstream s;
    s << "time,id,group,x,y,z,ux,uy,uz,speed,angleDeg\n" << std::setprecision(10);
    for (const auto& e : events)
    {
        const double z = D == 3 ? e.position[D - 1] : 0.0;
        const double uz = D == 3 ? e.velocity[D - 1] : 0.0;
        s << e.time << ',' << e.id << ',' << (e.group == dem::Group::crust ? "crust" : "sand")
          << ',' << e.position[0] << ',' << e.position[1] << ',' << z << ',' << e.velocity[0] << ','
          << e.velocity[1] << ',' << uz << ',' << e.speed << ',' << e.angleDeg << '\n';
    }
    replaceFile(path, s.str());
}

template <int D>
void writeRunSummary(const std::string& path, const std::vector<dem::TakeoffEvent<D>>& events,
                     const RunFigures& f)
{
    double speed = 0.0, angle = 0.0;
    long crust = 0;
    for (const auto& e : events)
    {
        speed += e.speed;
        angle += e.angleDeg;
        crust += e.group == dem::Group::crust;
    }
    const double n = static_cast<double>(events.size());
    const double nan = std::nan("");
    std::ostringstream s;
    s << "{\n"
      << "  \"uStar\": " << number(f.uStar) << ",\n"
      << "  \"responseTime\": " << (events.empty() ? "null" : number(events.front().time)) << ",\n"
      << "  \"entrained\": " << events.size() << ",\n"
      << "  \"entrainedCrust\": " << crust << ",\n"
      << "  \"meanSpeed\": " << number(events.empty() ? nan : speed / n) << ",\n"
      << "  \"meanAngleDeg\": " << number(events.empty() ? nan : angle / n) << ",\n"
      << "  \"bondsBroken\": " << f.bondsBroken << ",\n"
      << "  \"simulatedTime\": " << number(f.simulatedTime) << ",\n"
      << "  \"wallTime\": " << number(f.wallTime) << ",\n"
      << "  \"stoppedEarly\": " << (f.stoppedEarly ? "true" : "false") << ",\n"
      << "  \"dimension\": " << f.dimension << ",\n"
      << "  \"grains\": " << f.grains << ",\n"
      << "  \"crustGrains\": " << f.crustGrains << ",\n"
      << "  \"bonds\": " << f.bonds << ",\n"
      << "  \"timeStep\": " << number(f.timeStep) << ",\n"
      << "  \"stiffnessScale\": " << number(f.stiffnessScale) << ",\n"
      << "  \"surfaceHeight\": " << number(f.surfaceHeight) << ",\n"
      << "  \"zeroPlane\": " << number(f.zeroPlane) << "\n"
      << "}\n";
    replaceFile(path, s.str());
}

template void writeTakeoffCsv(const std::string&, const std::vector<dem::TakeoffEvent<2>>&);
template void writeTakeoffCsv(const std::string&, const std::vector<dem::TakeoffEvent<3>>&);
template void writeRunSummary(const std::string&, const std::vector<dem::TakeoffEvent<2>>&,
                              const RunFigures&);
template void writeRunSummary(const std::string&, const std::vector<dem::TakeoffEvent<3>>&,
                              const RunFigures&);

} // namespace entrain
