// The table of per-grain fields (Particles::forEachField, Simulation::forEachGrainField): it lists
// every array once, and what goes through it keeps the arrays in step.
#include "TestHelpers.H"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace dem;
using namespace dem::test;

template <class T> class ParticlesTest : public ::testing::Test
{
};
TYPED_TEST_SUITE(ParticlesTest, Dimensions);

// Particles holds nothing but its per-grain vectors, so an array missing from the table shows as
// a class larger than the vectors the table visits.
TYPED_TEST(ParticlesTest, TableListsEveryArrayOnceByName)
{
    constexpr int D = TypeParam::value;
    Particles<D> p;
    std::size_t fields = 0;
    std::set<std::string> names;
    p.forEachField(
        [&](auto&, const GrainField& field)
        {
            ++fields;
            names.insert(field.name);
        });
    EXPECT_EQ(names.size(), fields) << "two fields share a name";
    EXPECT_EQ(fields * sizeof(std::vector<double>), sizeof(Particles<D>))
        << "a member of Particles is missing from forEachField";
}

TYPED_TEST(ParticlesTest, AddRemoveAndPermuteKeepEveryArrayInStep)
{
    constexpr int D = TypeParam::value;
    Particles<D> p;
    for (int k = 0; k < 5; ++k)
    {
        p.add(vec<D>(k * diameter, radius, 0.0), radius * (1.0 + 0.1 * k), density, Group::sand,
              10 + k);
    }
    auto sizes = [&]()
    {
        std::set<std::size_t> s;
        p.forEachField([&](const auto& values, const GrainField&) { s.insert(values.size()); });
        return s;
    };
    EXPECT_EQ(sizes(), std::set<std::size_t>{5});
    EXPECT_EQ(p.inverseInertia[2], 1.0 / (0.4 * p.mass[2] * p.radius[2] * p.radius[2]));
    p.removeIf({false, true, false, true, false});
    EXPECT_EQ(sizes(), std::set<std::size_t>{3});
    p.permute({2, 0, 1});
    EXPECT_EQ(p.id, (std::vector<std::int64_t>{14, 10, 12}));
    EXPECT_EQ(p.radius[0], radius * (1.0 + 0.1 * 4));
    EXPECT_EQ(p.position[0][0], 4 * diameter);
    p.clear();
    EXPECT_EQ(sizes(), std::set<std::size_t>{0});
}

// The engine's table is the grains' one and its per-grain contact state with the walls.
TYPED_TEST(ParticlesTest, EngineTableAddsTheWallSprings)
{
    constexpr int D = TypeParam::value;
    Simulation<D> sim(box<D>(10 * diameter, 10 * diameter), ContactParameters{});
    sim.addGrain(vec<D>(diameter, radius, diameter), radius, density);
    std::size_t particleFields = 0, engineFields = 0;
    sim.particles().forEachField([&](const auto&, const GrainField&) { ++particleFields; });
    sim.forEachGrainField(
        [&](const auto& values, const GrainField&)
        {
            ++engineFields;
            EXPECT_EQ(values.size(), 1u);
        });
    EXPECT_EQ(engineFields, particleFields + 2);
}

namespace
{
template <class T> T sentinel()
{
    if constexpr (std::is_enum_v<T>)
    {
        return T{1};
    }
    else if constexpr (std::is_arithmetic_v<T>)
    {
        return T{7};
    }
    else
    {
        return T::Constant(7.0);
    }
}
} // namespace

// The fields flagged derived are those setMass computes (from mass and radius), and no other:
// where they are not sent, setMass restores them.
TYPED_TEST(ParticlesTest, SetMassWritesTheDerivedFieldsAndNoOther)
{
    constexpr int D = TypeParam::value;
    Particles<D> p;
    p.add(vec<D>(diameter, radius, diameter), radius, density, Group::sand, 0);
    p.forEachField(
        [](auto& values, const GrainField&)
        { values[0] = sentinel<typename std::decay_t<decltype(values)>::value_type>(); });
    p.radius[0] = radius;
    p.setMass(0, grainMass());
    p.forEachField(
        [](const auto& values, const GrainField& field)
        {
            const std::string name = field.name;
            if (name == "mass" || name == "radius") // what it is computed from
            {
                return;
            }
            const bool changed =
                !(values[0] == sentinel<typename std::decay_t<decltype(values)>::value_type>());
            EXPECT_EQ(changed, field.has(GrainField::derived)) << name;
        });
}
