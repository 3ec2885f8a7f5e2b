// ASCII VTK XML PolyData writers and the .pvd series file.
#include "VtkWriter.H"

#include "ReplaceFile.H"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace dem
{

namespace
{
template <int D> void put3(std::ostream& os, const Vec<D>& v)
{
    os << v[0] << ' ' << v[1] << ' ' << (D == 3 ? v[D - 1] : 0.0) << '\n';
}

template <int D> Eigen::Vector3d spin3(const Spin<D>& w)
{
    if constexpr (D == 2)
    {
        return Eigen::Vector3d(0.0, 0.0, w);
    }
    else
    {
        return w;
    }
}

void header(std::ostream& os, std::size_t points, std::size_t lines)
{
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "<PolyData>\n"
       << "<Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"" << (lines ? 0 : points)
       << "\" NumberOfLines=\"" << lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
}
} // namespace

template <int D>
void writeGrainsVtp(const std::string& path, const Simulation<D>& sim, const std::vector<int>& rank)
{
    const auto& p = sim.particles();
    const std::size_t n = p.size();
    std::ostringstream os;
    os << std::setprecision(9);
    header(os, n, 0);
    os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& x : p.position)
    {
        put3<D>(os, x);
    }
    os << "</DataArray>\n</Points>\n";
    // One vertex per grain, so that ParaView draws points (and glyphs) without a filter.
    os << "<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << i << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << i + 1 << '\n';
    }
    os << "</DataArray>\n</Verts>\n";
    os << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    os << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (double r : p.radius)
    {
        os << r << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
          "format=\"ascii\">\n";
    for (const auto& v : p.velocity)
    {
        put3<D>(os, v);
    }
    os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"angularVelocity\" "
          "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& w : p.angularVelocity)
    {
        const Eigen::Vector3d s = spin3<D>(w);
        os << s[0] << ' ' << s[1] << ' ' << s[2] << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"group\" format=\"ascii\">\n";
    for (auto g : p.group)
    {
        os << static_cast<int>(g) << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"exposed\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << p.exposure[i] << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"entrained\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << int(p.entrained[i]) << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (auto id : p.id)
    {
        os << id << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"rank\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        os << (i < rank.size() ? rank[i] : 0) << '\n';
    }
    os << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    replaceFile(path, os.str());
}

template <int D> void writeBondsVtp(const std::string& path, const Simulation<D>& sim)
{
    const auto& p = sim.particles();
    std::vector<const Bond<D>*> intact;
    for (const auto& b : sim.bonds())
    {
        if (!b.broken)
        {
            intact.push_back(&b);
        }
    }
    std::ostringstream os;
    os << std::setprecision(9);
    header(os, 2 * intact.size(), intact.size());
    os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Bond<D>* b : intact)
    {
        // The second end is the first grain's partner as the bond sees it (across the periodic
        // boundary the line is drawn to the nearby image).
        const Vec<D> xi = p.position[b->i];
        put3<D>(os, xi);
        put3<D>(os, Vec<D>(xi - sim.box().minimumImage(xi, p.position[b->j])));
    }
    os << "</DataArray>\n</Points>\n";
    os << "<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < intact.size(); ++k)
    {
        os << 2 * k << ' ' << 2 * k + 1 << '\n';
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < intact.size(); ++k)
    {
        os << 2 * (k + 1) << '\n';
    }
    os << "</DataArray>\n</Lines>\n<CellData Scalars=\"sigmaRatio\" Vectors=\"force\">\n";
    std::ostringstream force, sigma, tau;
    force << std::setprecision(9);
    sigma << std::setprecision(9);
    tau << std::setprecision(9);
    for (const Bond<D>* b : intact)
    {
        const Vec<D> nrm = sim.box().minimumImage(p.position[b->i], p.position[b->j]).normalized();
        put3<D>(force, Vec<D>(b->normalForce * nrm + b->shearForce));
        double bending = 0.0, twist = 0.0;
        if constexpr (D == 2)
        {
            bending = std::abs(b->moment);
        }
        else
        {
            twist = std::abs(b->moment.dot(nrm));
            bending = (b->moment - b->moment.dot(nrm) * nrm).norm();
        }
        sigma << bond::tensileStress(b->normalForce, bending, b->radius) / b->normalStrength
              << '\n';
        tau << bond::shearStress(b->shearForce.norm(), twist, b->radius) / b->shearStrength << '\n';
    }
    os << "<DataArray type=\"Float64\" Name=\"force\" NumberOfComponents=\"3\" format=\"ascii\">\n"
       << force.str() << "</DataArray>\n"
       << "<DataArray type=\"Float64\" Name=\"sigmaRatio\" format=\"ascii\">\n"
       << sigma.str() << "</DataArray>\n"
       << "<DataArray type=\"Float64\" Name=\"tauRatio\" format=\"ascii\">\n"
       << tau.str() << "</DataArray>\n"
       << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    replaceFile(path, os.str());
}

void PvdSeries::add(double time, const std::string& file)
{
    entries_.emplace_back(time, file);
    std::ostringstream os;
    os << std::setprecision(10)
       << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, f] : entries_)
    {
        os << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
    }
    os << "</Collection>\n</VTKFile>\n";
    replaceFile(path_, os.str());
}

template void writeGrainsVtp(const std::string&, const Simulation<2>&, const std::vector<int>&);
template void writeGrainsVtp(const std::string&, const Simulation<3>&, const std::vector<int>&);
template void writeBondsVtp(const std::string&, const Simulation<2>&);
template void writeBondsVtp(const std::string&, const Simulation<3>&);

} // namespace dem
