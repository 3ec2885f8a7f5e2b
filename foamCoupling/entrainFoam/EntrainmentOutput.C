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
// The comma-separated cells of one line of a table.
std::vector<std::string> csvCells(const std::string& line)
{
    std::istringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ','))
    {
        cells.push_back(cell);
    }
    return cells;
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
void writeBondBreaksCsv(const std::string& path, const std::vector<dem::BondBreak<D>>& breaks,
                        double surfaceHeight, double diameter, double plateLength)
{
    std::ostringstream s;
    s << "time,i,j,mode,x,y,z,depth,crackDistance\n" << std::setprecision(10);
    for (const auto& e : breaks)
    {
        const double x = e.position[0] / diameter, y = e.position[1];
        s << e.time << ',' << e.i << ',' << e.j << ',' << dem::failureName(e.failure) << ','
          << e.position[0] << ',' << y << ',' << (D == 3 ? e.position[D - 1] : 0.0) << ','
          << (surfaceHeight - y) / diameter << ',';
        if (plateLength > 0.0)
        {
            s << std::abs(x - plateLength * std::round(x / plateLength));
        }
        s << '\n';
    }
    replaceFile(path, s.str());
}

template <int D> std::vector<dem::BondBreak<D>> readBondBreaksCsv(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    if (!in || !std::getline(in, line) || line.rfind("time,i,j,mode", 0) != 0)
    {
        throw std::runtime_error(path + ": missing or not a table of broken bonds");
    }
    std::vector<dem::BondBreak<D>> breaks;
    while (std::getline(in, line))
    {
        const std::vector<std::string> cells = csvCells(line);
        if (cells.size() < 7)
        {
            throw std::runtime_error(path + ": malformed row '" + line + "'");
        }
        dem::BondBreak<D> e;
        e.time = std::stod(cells[0]);
        e.i = std::stoll(cells[1]);
        e.j = std::stoll(cells[2]);
        for (int m = 0; m <= 4; ++m)
        {
            if (cells[3] == dem::failureName(static_cast<dem::BondFailure>(m)))
            {
                e.failure = static_cast<dem::BondFailure>(m);
            }
        }
        for (int a = 0; a < D; ++a)
        {
            e.position[a] = std::stod(cells[4 + (a < 2 ? a : 2)]);
        }
        breaks.push_back(e);
    }
    return breaks;
}

template <int D> std::vector<dem::TakeoffEvent<D>> readTakeoffCsv(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    if (!in || !std::getline(in, line) || line.rfind("time,id,group", 0) != 0)
    {
        throw std::runtime_error(path + ": missing or not a take-off table");
    }
    std::vector<dem::TakeoffEvent<D>> events;
    while (std::getline(in, line))
    {
        const std::vector<std::string> cells = csvCells(line);
        if (cells.size() != 11)
        {
            throw std::runtime_error(path + ": malformed row '" + line + "'");
        }
        dem::TakeoffEvent<D> e;
        e.time = std::stod(cells[0]);
        e.id = std::stoll(cells[1]);
        e.group = cells[2] == "crust" ? dem::Group::crust : dem::Group::sand;
        for (int a = 0; a < D; ++a)
        {
            const int column = a < 2 ? a : 2; // x, y, z
            e.position[a] = std::stod(cells[3 + column]);
            e.velocity[a] = std::stod(cells[6 + column]);
        }
        e.speed = std::stod(cells[9]);
        e.angleDeg = std::stod(cells[10]);
        events.push_back(e);
    }
    return events;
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
      << "  \"uStar\": " << jsonNumber(f.uStar) << ",\n"
      << "  \"responseTime\": " << (events.empty() ? "null" : jsonNumber(events.front().time))
      << ",\n"
      << "  \"entrained\": " << events.size() << ",\n"
      << "  \"entrainedCrust\": " << crust << ",\n"
      << "  \"meanSpeed\": " << jsonNumber(events.empty() ? nan : speed / n) << ",\n"
      << "  \"meanAngleDeg\": " << jsonNumber(events.empty() ? nan : angle / n) << ",\n"
      << "  \"bondsBroken\": " << f.bondsBroken << ",\n"
      << "  \"bondsBrokenBy\": {\"tension\": " << f.bondsBrokenBy[1]
      << ", \"bending\": " << f.bondsBrokenBy[2] << ", \"shear\": " << f.bondsBrokenBy[3]
      << ", \"twist\": " << f.bondsBrokenBy[4] << "},\n"
      << "  \"crustTravel\": " << jsonNumber(f.crustTravel) << ",\n"
      << "  \"sandTravel\": " << jsonNumber(f.sandTravel) << ",\n"
      << "  \"crustSpeed\": " << jsonNumber(f.crustSpeed) << ",\n"
      << "  \"sandSpeed\": " << jsonNumber(f.sandSpeed) << ",\n"
      << "  \"simulatedTime\": " << jsonNumber(f.simulatedTime) << ",\n"
      << "  \"wallTime\": " << jsonNumber(f.wallTime) << ",\n"
      << "  \"cpuTime\": " << jsonNumber(f.cpuTime) << ",\n"
      << "  \"stoppedEarly\": " << (f.stoppedEarly ? "true" : "false") << ",\n"
      << "  \"dimension\": " << f.dimension << ",\n"
      << "  \"grains\": " << f.grains << ",\n"
      << "  \"crustGrains\": " << f.crustGrains << ",\n"
      << "  \"bonds\": " << f.bonds << ",\n"
      << "  \"timeStep\": " << jsonNumber(f.timeStep) << ",\n"
      << "  \"stiffnessScale\": " << jsonNumber(f.stiffnessScale) << ",\n"
      << "  \"surfaceHeight\": " << jsonNumber(f.surfaceHeight) << ",\n"
      << "  \"zeroPlane\": " << jsonNumber(f.zeroPlane) << ",\n"
      << "  \"coupling\": \"" << f.coupling << "\"";
    if (!f.windProfile.empty())
    {
        s << ",\n"
          << "  \"windProfile\": \"" << f.windProfile << "\"";
    }
    if (!f.liftModel.empty() && f.liftModel != "none")
    {
        s << ",\n"
          << "  \"liftModel\": \"" << f.liftModel << "\"";
    }
    if (!f.turbulence.empty() && f.turbulence != "none")
    {
        s << ",\n"
          << "  \"turbulence\": \"" << f.turbulence << "\",\n"
          << "  \"gustSeed\": " << jsonNumber(f.gustSeed) << ",\n"
          << "  \"wallTimeGusts\": " << jsonNumber(f.wallTimeGusts);
    }
    if (f.partitioned)
    {
        s << ",\n"
          << "  \"grainShare\": " << jsonNumber(f.grainShare) << ",\n"
          << "  \"dragPartitionFactorStart\": " << jsonNumber(f.partitionFactorStart) << ",\n"
          << "  \"dragPartitionFactorEnd\": " << jsonNumber(f.partitionFactorEnd) << ",\n"
          << "  \"logLawDragRatioStart\": " << jsonNumber(f.logLawDragRatioStart);
    }
    if (f.coupling != "prescribed")
    {
        s << ",\n"
          << "  \"couplingInterval\": " << f.couplingInterval << ",\n"
          << "  \"fluidTimeStep\": " << jsonNumber(f.fluidTimeStep) << ",\n"
          << "  \"spinUpTime\": " << jsonNumber(f.spinUpTime) << ",\n"
          << "  \"bedShearRatio\": " << jsonNumber(f.bedShearRatio) << ",\n"
          << "  \"momentumImbalance\": " << jsonNumber(f.momentumImbalance) << ",\n"
          << "  \"wallTimeDem\": " << jsonNumber(f.wallTimeDem) << ",\n"
          << "  \"wallTimeFluid\": " << jsonNumber(f.wallTimeFluid) << ",\n"
          << "  \"wallTimeExchange\": " << jsonNumber(f.wallTimeExchange);
    }
    if (f.porousBed)
    {
        s << ",\n"
          << "  \"couplingBed\": \"porous\",\n"
          << "  \"grainShearRatio\": " << jsonNumber(f.grainShearRatio) << ",\n"
          << "  \"largestSolidFraction\": " << jsonNumber(f.largestSolidFraction) << ",\n"
          << "  \"roughnessLength\": " << jsonNumber(f.roughnessLength) << ",\n"
          << "  \"displacementHeight\": " << jsonNumber(f.displacementHeight);
    }
    s << "\n}\n";
    replaceFile(path, s.str());
}

template void writeTakeoffCsv(const std::string&, const std::vector<dem::TakeoffEvent<2>>&);
template void writeTakeoffCsv(const std::string&, const std::vector<dem::TakeoffEvent<3>>&);
template void writeBondBreaksCsv(const std::string&, const std::vector<dem::BondBreak<2>>&, double,
                                 double, double);
template void writeBondBreaksCsv(const std::string&, const std::vector<dem::BondBreak<3>>&, double,
                                 double, double);
template std::vector<dem::BondBreak<2>> readBondBreaksCsv(const std::string&);
template std::vector<dem::BondBreak<3>> readBondBreaksCsv(const std::string&);
template std::vector<dem::TakeoffEvent<2>> readTakeoffCsv(const std::string&);
template std::vector<dem::TakeoffEvent<3>> readTakeoffCsv(const std::string&);
template void writeRunSummary(const std::string&, const std::vector<dem::TakeoffEvent<2>>&,
                              const RunFigures&);
template void writeRunSummary(const std::string&, const std::vector<dem::TakeoffEvent<3>>&,
                              const RunFigures&);

} // namespace entrain
