// Binary bed file: little-endian doubles and integers in a fixed order, FNV-1a checksum at the end.
#include "BedFile.H"

#include "ReplaceFile.H"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace dem
{

namespace
{
constexpr char magic[8] = {'E', 'N', 'T', 'R', 'B', 'E', 'D', '\0'};

std::uint64_t fnv1a(const char* data, std::size_t n)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (std::size_t i = 0; i < n; ++i)
    {
        h ^= static_cast<unsigned char>(data[i]);
        h *= 1099511628211ULL;
    }
    return h;
}

class Writer
{
public:
    template <class T> void put(const T& v)
    {
        const char* c = reinterpret_cast<const char*>(&v);
        buffer_.insert(buffer_.end(), c, c + sizeof(T));
    }
    template <int D> void putVec(const Vec<D>& v)
    {
        for (int a = 0; a < D; ++a)
        {
            put(v[a]);
        }
    }
    template <int D> void putSpin(const Spin<D>& s)
    {
        if constexpr (D == 2)
        {
            put(s);
        }
        else
        {
            putVec<3>(s);
        }
    }
    // A per-grain field's value: an integer or a group as itself, a vector by components.
    template <class T> void putValue(const T& v)
    {
        if constexpr (std::is_enum_v<T>)
        {
            put(static_cast<std::underlying_type_t<T>>(v));
        }
        else if constexpr (std::is_arithmetic_v<T>)
        {
            put(v);
        }
        else
        {
            for (Eigen::Index a = 0; a < v.size(); ++a)
            {
                put(v[a]);
            }
        }
    }
    const std::vector<char>& data() const { return buffer_; }

private:
    std::vector<char> buffer_;
};

class Reader
{
public:
    Reader(std::string path, std::vector<char> data)
        : path_(std::move(path)), data_(std::move(data))
    {
    }
    template <class T> T get()
    {
        if (pos_ + sizeof(T) > data_.size())
        {
            throw BedFileError(path_, "truncated: the file ends before the data it announces "
                                      "(delete it and create the bed again)");
        }
        T v;
        std::memcpy(&v, data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    double getFinite(const char* what)
    {
        const double v = get<double>();
        if (!std::isfinite(v))
        {
            throw BedFileError(path_, std::string("corrupted: a non-finite ") + what);
        }
        return v;
    }
    template <int D> Vec<D> getVec(const char* what)
    {
        Vec<D> v;
        for (int a = 0; a < D; ++a)
        {
            v[a] = getFinite(what);
        }
        return v;
    }
    template <int D> Spin<D> getSpin(const char* what)
    {
        if constexpr (D == 2)
        {
            return getFinite(what);
        }
        else
        {
            return getVec<3>(what);
        }
    }
    // A per-grain field's value as putValue wrote it; floating-point values must be finite.
    template <class T> void getValue(T& v, const char* what)
    {
        if constexpr (std::is_enum_v<T>)
        {
            v = static_cast<T>(get<std::underlying_type_t<T>>());
        }
        else if constexpr (std::is_floating_point_v<T>)
        {
            v = getFinite(what);
        }
        else if constexpr (std::is_integral_v<T>)
        {
            v = get<T>();
        }
        else
        {
            for (Eigen::Index a = 0; a < v.size(); ++a)
            {
                v[a] = getFinite(what);
            }
        }
    }
    std::string getText(const char* what)
    {
        const auto n = get<std::uint32_t>();
        if (n > data_.size() - pos_)
        {
            throw BedFileError(path_,
                               std::string("corrupted: the ") + what + " is longer than the file");
        }
        std::string text(data_.data() + pos_, n);
        pos_ += n;
        return text;
    }
    std::size_t position() const { return pos_; }
    const std::string& path() const { return path_; }
    std::uint32_t version = 0;

private:
    std::string path_;
    std::vector<char> data_;
    std::size_t pos_ = 0;
};

std::vector<char> slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw BedFileError(path, "cannot be opened (no bed yet? create it with the case's Allrun)");
    }
    return std::vector<char>((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
}

// Checks magic, version and checksum; returns a reader positioned after the version.
Reader open(const std::string& path)
{
    std::vector<char> data = slurp(path);
    if (data.empty())
    {
        throw BedFileError(path, "is empty (delete it and create the bed again)");
    }
    if (data.size() < sizeof(magic) + 4 + 8 || std::memcmp(data.data(), magic, sizeof(magic)) != 0)
    {
        throw BedFileError(path, "is not a bed file of this solver (wrong magic number)");
    }
    std::uint64_t stored;
    std::memcpy(&stored, data.data() + data.size() - 8, 8);
    const std::uint64_t computed = fnv1a(data.data(), data.size() - 8);
    Reader r(path, std::move(data));
    for (std::size_t k = 0; k < sizeof(magic); ++k)
    {
        r.get<char>();
    }
    r.version = r.get<std::uint32_t>();
    if (r.version < 1 || r.version > bedFileVersion)
    {
        std::ostringstream msg;
        msg << "has format version " << r.version << ", this solver reads versions 1 to "
            << bedFileVersion << " (create the bed again)";
        throw BedFileError(path, msg.str());
    }
    if (stored != computed)
    {
        throw BedFileError(path, "corrupted or truncated: checksum mismatch (delete it and "
                                 "create the bed again)");
    }
    return r;
}

template <class T> bool isZero(const T& v)
{
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
    {
        return v == T{};
    }
    else
    {
        return (v.array() == 0.0).all();
    }
}

BedFileInfo getInfo(Reader& r)
{
    BedFileInfo info;
    info.dimension = r.get<std::int32_t>();
    info.nominalDiameter = r.getFinite("diameter");
    info.density = r.getFinite("density");
    info.seed = r.get<std::uint64_t>();
    info.grains = r.get<std::int64_t>();
    info.bonds = r.get<std::int64_t>();
    if (r.version >= 2)
    {
        info.recipe = r.getText("recipe");
    }
    if ((info.dimension != 2 && info.dimension != 3) || info.grains < 0 || info.bonds < 0)
    {
        throw BedFileError(r.path(), "corrupted header");
    }
    return info;
}
} // namespace

template <int D>
void writeBed(const std::string& path, const Simulation<D>& sim, const BedFileInfo& info)
{
    const auto& p = sim.particles();
    const auto contacts = sim.contactHistory();
    Writer w;
    for (char c : magic)
    {
        w.put(c);
    }
    w.put(bedFileVersion);
    w.put(static_cast<std::int32_t>(D));
    w.put(info.nominalDiameter);
    w.put(info.density);
    w.put(info.seed);
    w.put(static_cast<std::int64_t>(p.size()));
    w.put(static_cast<std::int64_t>(sim.bonds().size()));
    w.put(static_cast<std::uint32_t>(info.recipe.size()));
    for (char c : info.recipe)
    {
        w.put(c);
    }
    w.put(static_cast<std::int64_t>(contacts.size()));
    w.putVec<D>(sim.box().length);
    w.put(static_cast<std::uint8_t>(sim.box().topWall));
    w.put(sim.time());
    w.put(static_cast<std::int64_t>(sim.steps()));
    w.put(static_cast<std::int64_t>(sim.bondsBroken()));
    // A grain's record is its saved fields in the table's order (Simulation::forEachGrainField):
    // id, group, radius, mass, fixed (one byte), position, velocity, angular velocity, force,
    // torque, the bottom and top wall springs; BedFile.GrainRecordHasTheLayoutOfVersions1And2
    // holds it to the format.
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        sim.forEachGrainField(
            [&](const auto& values, const GrainField& field)
            {
                if (field.has(GrainField::saved))
                {
                    w.putValue(values[i]);
                }
                else if (field.has(GrainField::savedAsFixed))
                {
                    w.put(static_cast<std::uint8_t>(isZero(values[i])));
                }
            });
    }
    for (const auto& c : contacts)
    {
        w.put(static_cast<std::int64_t>(c.idA));
        w.put(static_cast<std::int64_t>(c.idB));
        w.putVec<D>(c.shear);
    }
    for (const auto& b : sim.bonds())
    {
        w.put(static_cast<std::int64_t>(p.id[b.i]));
        w.put(static_cast<std::int64_t>(p.id[b.j]));
        w.put(b.radius);
        w.put(b.normalStrength);
        w.put(b.shearStrength);
        w.put(b.normalForce);
        w.putVec<D>(b.shearForce);
        w.putSpin<D>(b.moment);
        w.put(static_cast<std::uint8_t>(b.broken));
    }
    // The bond law's coefficients (the format holds parallelBond's, the one law there is).
    const ParallelBond* law = sim.bondModel().template as<ParallelBond>();
    if (!law)
    {
        throw BedFileError(path, std::string("cannot store bond model ") + sim.bondModel().name());
    }
    const BondParameters& bp = law->coeffs();
    w.put(bp.youngsModulus);
    w.put(bp.stiffnessRatio);
    w.put(bp.normalStrengthMin);
    w.put(bp.normalStrengthMax);
    w.put(bp.shearStrengthMin);
    w.put(bp.shearStrengthMax);
    w.put(static_cast<std::uint8_t>(bp.stiffness)); // version 3
    const std::uint64_t sum = fnv1a(w.data().data(), w.data().size());
    std::string content(w.data().begin(), w.data().end());
    content.append(reinterpret_cast<const char*>(&sum), sizeof(sum));
    try
    {
        replaceFile(path, content, true);
    }
    catch (const std::runtime_error& e)
    {
        throw BedFileError(path, e.what());
    }
}

BedFileInfo readBedInfo(const std::string& path)
{
    Reader r = open(path);
    return getInfo(r);
}

template <int D>
Simulation<D> readBed(const std::string& path, const ContactModel& contact,
                      const EngineSettings<D>& settings, BedFileInfo* infoOut)
{
    Reader r = open(path);
    const BedFileInfo info = getInfo(r);
    if (info.dimension != D)
    {
        std::ostringstream msg;
        msg << "holds a " << info.dimension << "D bed, the case is " << D
            << "D (create the bed again for this case)";
        throw BedFileError(path, msg.str());
    }
    const auto contactCount = r.get<std::int64_t>();
    Box<D> box;
    box.length = r.getVec<D>("box length");
    box.topWall = r.get<std::uint8_t>() != 0;
    const double time = r.getFinite("time");
    const auto steps = r.get<std::int64_t>();
    const auto broken = r.get<std::int64_t>();
    Simulation<D> sim(box, contact, settings);
    auto& p = sim.particles();
    std::vector<bool> fixed;
    // Each grain is appended to every per-grain array (the simulation is new: its forces are not
    // valid yet, and restoreState below rebuilds the list). What the file does not hold starts at
    // zero, as in a grain just added.
    for (long n = 0; n < info.grains; ++n)
    {
        bool fixedGrain = false;
        sim.forEachGrainField(
            [&](auto& values, const GrainField& field)
            {
                using T = typename std::decay_t<decltype(values)>::value_type;
                values.push_back(zeroValue<T>());
                if (field.has(GrainField::saved))
                {
                    r.getValue(values.back(), field.name);
                }
                else if (field.has(GrainField::savedAsFixed))
                {
                    fixedGrain = r.get<std::uint8_t>() != 0;
                }
            });
        const std::size_t i = p.size() - 1;
        if (!(p.radius[i] > 0.0) || !(p.mass[i] > 0.0))
        {
            throw BedFileError(path, "corrupted: a grain with a radius or mass <= 0");
        }
        p.setMass(i, p.mass[i]); // the inverse mass and inertia; a fixed grain is fixed below
        fixed.push_back(fixedGrain);
    }
    std::vector<ContactRecord<D>> contacts(contactCount);
    for (auto& c : contacts)
    {
        c.idA = r.get<std::int64_t>();
        c.idB = r.get<std::int64_t>();
        c.shear = r.getVec<D>("contact spring");
    }
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        index[p.id[i]] = i;
    }
    if (index.size() != p.size())
    {
        throw BedFileError(path, "corrupted: two grains share an id");
    }
    std::vector<Bond<D>> bonds(info.bonds);
    for (auto& b : bonds)
    {
        const auto a = index.find(r.get<std::int64_t>());
        const auto c = index.find(r.get<std::int64_t>());
        if (a == index.end() || c == index.end())
        {
            throw BedFileError(path, "corrupted: a bond names a grain that does not exist");
        }
        b.i = static_cast<std::int32_t>(a->second);
        b.j = static_cast<std::int32_t>(c->second);
        b.radius = r.getFinite("bond radius");
        b.normalStrength = r.getFinite("bond strength");
        b.shearStrength = r.getFinite("bond strength");
        b.normalForce = r.getFinite("bond force");
        b.shearForce = r.getVec<D>("bond force");
        b.moment = r.getSpin<D>("bond moment");
        b.broken = r.get<std::uint8_t>() != 0;
    }
    BondParameters bp;
    bp.youngsModulus = r.getFinite("bond modulus");
    bp.stiffnessRatio = r.getFinite("bond stiffness ratio");
    bp.normalStrengthMin = r.getFinite("bond strength");
    bp.normalStrengthMax = r.getFinite("bond strength");
    bp.shearStrengthMin = r.getFinite("bond strength");
    bp.shearStrengthMax = r.getFinite("bond strength");
    if (r.version >= 3)
    {
        const auto stiffness = r.get<std::uint8_t>();
        if (stiffness > static_cast<std::uint8_t>(BondStiffness::contact))
        {
            throw BedFileError(path, "corrupted: unknown bond stiffness choice");
        }
        bp.stiffness = static_cast<BondStiffness>(stiffness);
    }
    sim.setBondModel(bp);
    for (const auto& b : bonds)
    {
        const std::size_t k = sim.addBond(b.i, b.j, b.radius, b.normalStrength, b.shearStrength);
        sim.bonds()[k] = b;
    }
    sim.setBondsBroken(static_cast<std::size_t>(broken));
    for (std::size_t i = 0; i < fixed.size(); ++i)
    {
        if (fixed[i])
        {
            const auto v = p.velocity[i];
            const auto w = p.angularVelocity[i];
            sim.fixGrain(i);
            p.velocity[i] = v;
            p.angularVelocity[i] = w;
        }
    }
    sim.setTime(time, steps);
    sim.restoreState(contacts);
    if (infoOut)
    {
        *infoOut = info;
    }
    return sim;
}

template void writeBed(const std::string&, const Simulation<2>&, const BedFileInfo&);
template void writeBed(const std::string&, const Simulation<3>&, const BedFileInfo&);
template Simulation<2> readBed(const std::string&, const ContactModel&, const EngineSettings<2>&,
                               BedFileInfo*);
template Simulation<3> readBed(const std::string&, const ContactModel&, const EngineSettings<3>&,
                               BedFileInfo*);

} // namespace dem
