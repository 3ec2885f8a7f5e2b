// The DEM engine: grains in a box with periodic x (and z), walls at the bottom and top, gravity,
// contacts and bonds by the selected laws (models/), and external forces (wind drag) added
// through hooks. Its rooms: the grain storage (Particles.H), the neighbour list
// (NeighbourList.H), the force loops (ForceLoops.H), the integrator (Integrator.H: velocity
// Verlet for translation and rotation) and the sleeping grains (Sleeping.C); this class holds
// them together and owns the step.
//
// Usage (constant/demProperties, sub-dictionary "numerics"):
//   property          meaning                                                  unit  default
//   stiffnessScale    kn and ks are multiplied by this (a speed knob: the
//                     stable step grows as 1/sqrt(scale); changes the answer)  -     1
//   timeStepFactor    deltaT as a fraction of the stable limit                 -     0.2
//   skin              Verlet skin as a fraction of the smallest diameter       -     0.1
//   sleeping          grains at rest stop being integrated (SleepSettings)     -     off
//   sleepingCoeffs    speed, forceTolerance, checkInterval, quietChecks (below)
//   sortInterval      the grains renumbered along a space-filling curve every
//                     N list rebuilds (a speed knob: the same physics, the
//                     forces summed in another order)                          -     0 (off)
#pragma once

#include "Box.H"
#include "NeighbourList.H"
#include "Particles.H"
#include "models/BondModels.H"
#include "models/ContactModels.H"

#include <functional>
#include <vector>

namespace dem
{

// Sleeping grains (docs/numerics.md, "Sleeping grains"). A grain is quiet at a check when its
// speed and the speed of its surface (|omega| r) are at most `speed`, its net force is at most
// forceTolerance of its weight, and its net force changed by at most that since the previous
// check; after quietChecks consecutive quiet checks it falls asleep: its velocity and spin are set
// to zero and it is no longer integrated. Pairs, walls and bonds of sleeping grains among
// themselves are not computed (their loads are constant and kept); pairs and bonds with awake
// grains are. A sleeping grain wakes when its net force or torque moves away from the one it
// slept with by more than the tolerance (a load change, also of wind drag or exposure), when a
// touching awake grain moves faster than `speed`, or when one of its bonds breaks.
struct SleepSettings
{
    bool enabled = false;
    double speed = 1e-6;         // [m/s] quiet below this speed (and surface speed |omega| r)
    double forceTolerance = 0.1; // [grain weights m g] on the net force and on its change
    int checkInterval = 50;      // [steps] between two quiet checks
    int quietChecks = 20;        // consecutive quiet checks before a grain falls asleep

    // Throws InputError naming numerics/sleepingCoeffs/<key> if a value is out of range.
    void validate() const;
};

template <int D> struct EngineSettings
{
    Vec<D> gravity = gravityDown(); // [m/s^2]
    double stiffnessScale = 1.0;    // [-] multiplies kn and ks
    double skin = 0.0;              // [m] Verlet skin; 0 means 0.1 of the smallest diameter
    SleepSettings sleeping;         // off by default
    // [list rebuilds] numerics/sortInterval: the grains are re-sorted along a space-filling curve
    // (SpatialOrder.H) at every sortInterval-th rebuild of the steps, their springs and bonds with
    // them; 0: never (the default). Renumbers the grains (renumberings() counts it; code that
    // keeps values by grain index follows through addRenumberHook): not with sleeping grains or
    // a decomposition over ranks.
    int sortInterval = 0;

    static Vec<D> gravityDown()
    {
        Vec<D> g = Vec<D>::Zero();
        g[verticalAxis] = -9.81;
        return g;
    }
};

// The tangential spring of one touching pair, by global ids (for saving and restoring a state).
template <int D> struct ContactRecord
{
    std::int64_t idA = 0, idB = 0; // the spring belongs to the pair vector x_A - x_B
    Vec<D> shear = Vec<D>::Zero();
};

// The parts of a step that a domain decomposition over MPI ranks takes over (dem/Decomposition.H
// implements it). A serial run has none. The engine calls these a few times per step, never inside
// a loop over grains, so the serial path keeps its speed.
template <int D> class Simulation;

// A bond that broke: when, its grains (ids), how (BondFailure) and where (the midpoint of its
// grains' centres, in the box).
template <int D> struct BondBreak
{
    double time = 0.0;
    std::int64_t i = -1, j = -1;
    BondFailure failure = BondFailure::none;
    Vec<D> position = Vec<D>::Zero();
};
template <int D> class GhostExchange
{
public:
    virtual ~GhostExchange() = default;
    // At a rebuild, after the owned grains were wrapped into the box and before the neighbour
    // list is built: hand over the grains that left this rank's part, renew the ghosts.
    virtual void redistribute(Simulation<D>& sim) = 0;
    // Right after the neighbour list was built: keep the pairs this rank computes, restore their
    // springs, point the bonds at the new local indices.
    virtual void afterBuild(Simulation<D>& sim) = 0;
    // After the drift of a step without rebuild: the ghosts take their owners' new state.
    virtual void updateGhosts(Simulation<D>& sim) = 0;
    // After the pair, wall and bond forces: the forces on ghosts go back to their owners.
    virtual void returnGhostForces(Simulation<D>& sim) = 0;
    // True on every rank if the flag is true on any rank (the rebuild is collective).
    virtual bool anyRank(bool flag) = 0;
    // Every rank's values, concatenated in rank order, on every rank (collective).
    virtual std::vector<double> allGather(const std::vector<double>& local) = 0;
};

struct Energy
{
    double translational = 0.0; // [J]
    double rotational = 0.0;    // [J]
    double gravitational = 0.0; // [J] relative to y = 0
    double elastic = 0.0;       // [J] in the normal and tangential springs of contacts
    double bonds = 0.0;         // [J] in the intact bonds (their forces and moments)
    double kinetic() const { return translational + rotational; }
    double total() const { return translational + rotational + gravitational + elastic + bonds; }
};

// Where the mechanical energy went since the ledger was kept (Simulation::keepLedger): what the
// contacts between grains and with the walls dissipated (dashpots and friction, and the energy a
// tangential spring held when its contact opened), and the energy
// the bonds held when they broke (released: it leaves the bond's springs at the break). With these,
// the energy() at any time plus the ledger's total is the energy() when the ledger started, less
// what the force hooks (the wind) did, up to the integrator's error (docs/bombardment.md).
struct EnergyLedger
{
    double contacts = 0.0;      // [J] dissipated by grain–grain contacts
    double walls = 0.0;         // [J] dissipated by wall contacts
    double bondsReleased = 0.0; // [J] held by bonds as they broke
    double total() const { return contacts + walls + bondsReleased; }
};

template <int D> class Simulation
{
public:
    using VecD = Vec<D>;
    using SpinD = Spin<D>;
    // An external force model: adds to particles().force / torque once per step.
    using ForceHook = std::function<void(Simulation<D>&)>;

    // contact: the contact law (contact/model), or linearSpringDashpot's coefficients.
    Simulation(const Box<D>& box, const ContactModel& contact,
               const EngineSettings<D>& settings = {});

    // Grains 0 .. ownedGrains()-1 are this rank's own; in a decomposed run (dem/Decomposition.H)
    // ghost copies of grains owned by neighbouring ranks follow them. Serial: all grains.
    Particles<D>& particles() { return particles_; }
    const Particles<D>& particles() const { return particles_; }
    const Box<D>& box() const { return box_; }
    const ContactModel& contact() const { return contact_; }
    const VecD& gravity() const { return settings_.gravity; } // [m/s^2]
    const NeighbourList<D>& neighbours() const { return list_; }
    std::size_t ownedGrains() const { return particles_.size() - ghosts_; }
    // Attaches a decomposition (non-owning; it detaches itself when destroyed); nullptr detaches.
    // Sleeping grains are refused (InputError) with a decomposition over ranks. The next step
    // starts with a rebuild; forces that were valid stay valid.
    void setExchange(GhostExchange<D>* exchange);
    // Every rank's values concatenated in rank order, on every rank: collective in a decomposed
    // run, local itself in a serial one. For a figure of all grains that must come out the same
    // on every rank and rank count (the drag partition's factor, dem/Entrainment.H).
    std::vector<double> allGather(const std::vector<double>& local) const
    {
        return exchange_ ? exchange_->allGather(local) : local;
    }

    // Adds a grain at rest; returns its index. Invalidates forces and the neighbour list.
    std::size_t addGrain(const VecD& x, double radius, double density, Group group = Group::sand);
    // Removes the flagged grains (and their contact history and bonds).
    void removeGrains(const std::vector<bool>& remove);
    // A fixed grain keeps its position and spin (infinite mass and inertia).
    void fixGrain(std::size_t i);

    // Bonds: the law (crust/bondModel) applies to every bond; each bond has its own radius and
    // strengths. A BondParameters selects parallelBond with those coefficients.
    void setBondModel(const BondModel& b);
    const BondModel& bondModel() const { return bondModel_; }
    // Glues grains i and j with a parallel bond carrying no load yet; returns its index.
    std::size_t addBond(std::size_t i, std::size_t j, double radius, double normalStrength,
                        double shearStrength);
    const std::vector<Bond<D>>& bonds() const { return bonds_; }
    std::vector<Bond<D>>& bonds() { return bonds_; }
    std::size_t intactBonds() const;
    std::size_t bondsBroken() const { return bondsBroken_; }
    // This rank's bonds broken in the run, in the order they broke (a restart sets them back).
    const std::vector<BondBreak<D>>& bondBreaks() const { return breaks_; }
    std::vector<BondBreak<D>>& bondBreaks() { return breaks_; }
    // Bond normal stiffness per area [Pa/m] of a bond between grains of radii ri and rj.
    double bondNormalStiffness(double ri, double rj) const;

    // Contact history by grain ids, to save a state and to restore it after loading the grains.
    std::vector<ContactRecord<D>> contactHistory() const;
    // After loading grains with their forces and torques: rebuilds the neighbour list, restores
    // the springs, and takes the loaded forces as those of the current state, so that a run
    // continued from a saved state repeats the original one exactly (save after
    // refreshNeighbours(), which is what the writers do).
    void restoreState(const std::vector<ContactRecord<D>>& records);
    void setBondsBroken(std::size_t n) { bondsBroken_ = n; }
    std::vector<VecD>& wallShear(int wall) { return wallShear_[wall]; }
    const std::vector<VecD>& wallShear(int wall) const { return wallShear_[wall]; }
    void setTime(double t, long steps)
    {
        time_ = t;
        steps_ = steps;
    }

    // Stable limit [s] of the stiffest contact mode on the lightest grain (see docs/numerics.md).
    double criticalTimeStep() const;
    // Sets deltaT [s]; throws InputError("deltaT", ...) giving the limit if dt exceeds it.
    void setTimeStep(double dt);
    double timeStep() const { return dt_; }

    void addForceHook(ForceHook hook) { hooks_.push_back(std::move(hook)); }
    // Code that keeps values by grain index outside the grain table (forEachGrainField) between
    // steps follows the engine's renumberings through a hook: the spatial sort's
    // (EngineSettings::sortInterval) and removeGrains'. It is called right after the grain table
    // was renumbered, with order: new index k holds the grain of old index order[k] (shorter
    // than the old table when grains were removed). Like a force hook it must outlive the
    // simulation's steps. A decomposition over ranks renumbers its grains itself (storage access
    // below) and calls none.
    using RenumberHook = std::function<void(const std::vector<std::size_t>& order)>;
    void addRenumberHook(RenumberHook hook) { renumberHooks_.push_back(std::move(hook)); }

    // The energy ledger (EnergyLedger): on, the force loops also sum what the contacts dissipate
    // and what breaking bonds release (a slower instance of the pair loop; off by default).
    // Turning it on starts it from zero.
    void keepLedger(bool on)
    {
        ledgerOn_ = on;
        ledger_ = EnergyLedger{};
    }
    bool keepsLedger() const { return ledgerOn_; }
    const EnergyLedger& ledger() const { return ledger_; }

    void step();
    void run(long steps);

    // Changes the stiffness scale, keeping the tangential forces of the springs (their lengths are
    // rescaled); the time step must be set again.
    void setStiffnessScale(double scale);
    double stiffnessScale() const { return settings_.stiffnessScale; }
    // Rebuilds the neighbour list now (wraps positions into the box). It keeps the grains' order
    // (no spatial sort, and it does not count towards sortInterval), as restoreState does: what
    // is made from the list in the order of the grains (a crust's bond strengths, drawn pair by
    // pair) and what is saved by index after it stay what they are without the sort.
    void refreshNeighbours() { rebuild(SortRule::keep); }

    // Sleeping grains (SleepSettings). Changing the settings wakes every grain, and so do
    // removing or fixing grains and restoreState: a restart starts awake. Added grains start
    // awake and leave the others asleep.
    void setSleeping(const SleepSettings& sleeping);
    const SleepSettings& sleeping() const { return settings_.sleeping; }
    bool asleep(std::size_t i) const { return i < asleep_.size() && asleep_[i]; }
    std::size_t sleepingGrains() const { return sleepers_.size(); }
    // A force hook's way to report that the load of a sleeping grain changed: it wakes at the
    // end of this force evaluation. Hooks skip sleeping grains otherwise: the engine keeps the
    // hook force a grain had when it fell asleep.
    void wakeGrain(std::size_t i)
    {
        if (asleep(i) && !wakeRequest_[i])
        {
            wakeRequest_[i] = 1;
            wakeList_.push_back(static_cast<int>(i));
        }
    }
    // The owned grains that are awake, in index order (sleeping on; made up to date first).
    // Loops that have nothing to do for a grain at rest visit these instead of every grain.
    const std::vector<int>& awakeGrains()
    {
        if (!sleepListsValid_)
        {
            refreshSleepLists();
        }
        return awake_;
    }
    // Counts the changes of the set of sleeping grains (falls asleep, wake-ups, grains added or
    // removed): while it stands still, so do the sleeping grains, and what was computed from
    // them alone (an exposure map of the bed at rest) stays valid.
    long sleepTransitions() const { return sleepTransitions_; }
    // The grains that fell asleep at the end of the last step (after moving in it).
    const std::vector<int>& fellAsleepInLastStep() const { return fellAsleep_; }
    // Falls asleep and wake-ups since the start (diagnostics).
    long fallsAsleep() const { return fallsAsleep_; }
    long wakeUps() const { return wakeUps_; }
    void wakeAll();

    double time() const { return time_; }
    long steps() const { return steps_; }
    // How often the grains were renumbered by the spatial sort (EngineSettings::sortInterval).
    long renumberings() const { return renumberings_; }
    // How often the flat pair kernel made its near pairs again (updateNearPairs).
    long nearPairBuilds() const { return nearPairBuilds_; }
    std::size_t nearPairs() const { return nearPairs_.size(); }
    int sortInterval() const { return settings_.sortInterval; }
    // The rebuilds of the steps since the last sort (-1: none yet), and a restart's way back to
    // it, so that a continued run sorts at the rebuilds the written one did.
    long rebuildsSinceSort() const { return rebuildsSinceSort_; }
    void restoreRebuildsSinceSort(long n) { rebuildsSinceSort_ = n; }
    double skin() const { return skin_; }
    // [N/m] the contact law's stiffnesses after the stiffness scale
    double normalStiffness() const { return contact_.normalStiffness(); }
    double tangentialStiffness() const { return contact_.tangentialStiffness(); }

    Energy energy() const;
    double maxSpeed() const;
    // Number of touching grain pairs (wall contacts not counted).
    std::size_t contacts() const;
    // Contacts of each grain with other grains (for the coordination number).
    std::vector<int> contactsPerGrain() const;

    // ---- Storage access, for a domain decomposition (dem/Decomposition.H) and the bed file ----
    // These change what they name and nothing else: no forces invalidated, no list rebuilt, no
    // grain woken. They serve code that moves grains between simulations and keeps the rest in
    // step itself: it renumbers the grains only between forgetContactHistory() and the next
    // rebuild, holds bonds and springs by id meanwhile, and puts them back after the build.

    // The table of per-grain arrays: Particles::forEachField, then the engine's own per-grain
    // state, the tangential springs with the walls (what wallShear(0) and wallShear(1) return).
    // Appending or erasing a grain through it keeps every array in step.
    template <class Visitor> void forEachGrainField(Visitor&& visit)
    {
        visitGrainFields(*this, visit);
    }
    template <class Visitor> void forEachGrainField(Visitor&& visit) const
    {
        visitGrainFields(*this, visit);
    }
    // The last ghosts() grains are copies of grains that other ranks own (ownedGrains()).
    std::size_t ghosts() const { return ghosts_; }
    void setGhosts(std::size_t n) { ghosts_ = n; }
    // Sets the Verlet skin unless it is set: from the settings, else a tenth of the smallest
    // diameter. A decomposition passes the smallest radius on any rank, so that every rank
    // rebuilds with the same skin (left alone, the first rebuild takes its own grains').
    void chooseSkin(double smallestRadius);
    // Empties the neighbour list with its springs, so that the next build carries no spring over
    // by index (the grains are about to be renumbered).
    void forgetContactHistory()
    {
        list_.forgetHistory();
        nearPairsValid_ = false;
    }
    // Right after a build: keeps the pairs (i, j) of the list for which keep(i, j) is true.
    template <class Keep> void keepPairs(const Keep& keep)
    {
        list_.keepPairs(keep);
        nearPairsValid_ = false;
    }
    // Sets the spring of the listed pair (i, j), seen from i; false if the pair is not listed.
    bool setSpring(int i, int j, const VecD& spring)
    {
        nearPairsValid_ = false; // (a spring outside the near pairs must stay zero)
        return list_.setSpring(i, j, spring);
    }
    // This simulation without grains or bonds: box, contact, settings, bond parameters, skin,
    // time step (checked or not), time and step count. A decomposition gathers the whole system
    // into one.
    Simulation copyWithoutGrains() const;
    // ---- end of storage access ----

private:
    template <class Self, class Visitor> static void visitGrainFields(Self& sim, Visitor& visit)
    {
        sim.particles_.forEachField(visit);
        using F = GrainField;
        // Not ghosted: a ghost's owner computes its wall contacts.
        visit(sim.wallShear_[0], F{"bottomWallSpring", F::saved | F::migrates});
        visit(sim.wallShear_[1], F{"topWallSpring", F::saved | F::migrates});
    }

    Box<D> box_;
    ContactModel contact_; // scaled by settings_.stiffnessScale
    EngineSettings<D> settings_;
    Particles<D> particles_;
    NeighbourList<D> list_;
    std::vector<VecD> positionAtBuild_;
    std::vector<double> pairColumns_; // the flat pair kernel's columns (ForceLoops.H)
    std::vector<int> contactPairs_;   // and the pairs of its block's contacts
    // The flat pair kernel's near pairs (updateNearPairs): the list's pairs closer than a tenth
    // of the skin at positionAtNearBuild_, in the list's order.
    std::vector<int> nearPairs_;
    std::vector<VecD> positionAtNearBuild_;
    bool nearPairsValid_ = false;
    bool nearPairsAreAll_ = false; // the whole list, until it is built again
    long nearPairBuilds_ = 0;
    std::vector<VecD> wallShear_[2];  // tangential springs with the bottom [0] and top [1] walls
    std::vector<int> wallCandidates_; // grains within a skin of a wall at the last rebuild
    std::vector<ForceHook> hooks_;
    std::vector<RenumberHook> renumberHooks_;
    BondModel bondModel_;
    std::vector<Bond<D>> bonds_;
    std::size_t bondsBroken_ = 0;
    std::vector<BondBreak<D>> breaks_;
    bool ledgerOn_ = false;
    EnergyLedger ledger_;

    double skin_ = 0.0;
    double dt_ = 0.0;
    double time_ = 0.0;
    long steps_ = 0;
    long renumberings_ = 0;
    long rebuildsSinceSort_ = -1; // -1: never sorted (the first rebuild sorts)
    bool forcesValid_ = false;
    bool rebuildDue_ = false; // the neighbour list is not of the current grains
    bool timeStepChecked_ = false;
    double maxDisplacement2_ = 0.0;
    GhostExchange<D>* exchange_ = nullptr;
    std::size_t ghosts_ = 0; // the last ghosts_ grains are ghosts (zero in a serial run)

    // Sleeping grains: per grain flags and the constant loads of the sleeping ones.
    std::vector<std::uint8_t> asleep_;
    std::vector<std::uint8_t> wakeRequest_; // set by a fast touching grain or a broken bond
    std::vector<std::uint8_t> changing_;    // grains falling asleep or waking in this transition
    std::vector<int> quiet_;         // consecutive quiet checks; -1: asleep, no reference yet
    std::vector<VecD> checkForce_;   // [N] net force at the last check
    std::vector<VecD> restForce_;    // [N] asleep: gravity + walls + sleeping partners
    std::vector<SpinD> restTorque_;  // [N m]
    std::vector<VecD> sleepForce_;   // [N] asleep: the net force it sleeps with
    std::vector<SpinD> sleepTorque_; // [N m]
    std::vector<int> awake_;         // owned grains that are integrated
    std::vector<int> sleepers_;
    std::vector<int> borderSleepers_; // sleeping, with an awake grain in the list or a bond
    std::vector<int> wakeList_;       // sleeping grains with a wake request
    std::vector<int> activeRows_;     // list rows holding a pair with an awake grain
    std::vector<VecD> hookForce_;     // [N] force of the hooks at the step before a check
    std::vector<SpinD> hookTorque_;   // [N m]
    bool sleepListsValid_ = false;
    long fallsAsleep_ = 0, wakeUps_ = 0;
    long sleepTransitions_ = 0;
    std::vector<int> fellAsleep_; // in the last step

    // What a rebuild does with the grain order when the spatial sort is on: a step's rebuild
    // sorts when sortInterval of them have passed since the last sort (or there was none); the
    // others (refreshNeighbours, restoreState) keep the order and are not counted.
    enum class SortRule
    {
        whenDue,
        keep
    };
    void rebuild(SortRule sort = SortRule::whenDue);
    // Renumbers the grains along the space-filling curve (EngineSettings::sortInterval) and calls
    // the renumber hooks.
    void sortGrains();
    // advanceHistory = false evaluates the forces of the current state without adding the step's
    // increments to the springs and bonds (the first evaluation, after a change of the grains).
    void computeForces(bool advanceHistory = true);
    // The force loops, one instance per law: the engine dispatches once per loop (visit).
    template <class Law, bool Sleeping, bool Ledger>
    void pairForces(const Law& law, double historyDt);
    // The same without sleeping grains or the ledger, vectorised over the pairs (ForceLoops.H).
    template <class Law> void pairForcesFlat(const Law& law, double historyDt);
    // Makes nearPairs_ again when a grain has moved half their margin since they were made.
    void updateNearPairs();
    template <class Law> void wallForces(const Law& law, double historyDt);
    template <class Law> void wallForcesFlat(const Law& law, double historyDt);
    template <class Law> void bondForces(const Law& law, double historyDt);
    // The force and torque of grain i's contact with a wall at the given velocity and spin.
    template <class Law>
    void wallContact(const Law& law, int i, int wall, const VecD& velocity, const SpinD& spin,
                     VecD& shear, double historyDt, VecD& force, SpinD& torque,
                     double* dissipated = nullptr) const;
    // Sleeping: the transitions, the lists of awake grains and active rows, the loads of pairs and
    // bonds between grains at rest (zero velocity: springs only).
    void fallAsleep();
    void updateSleepers();
    void applyWakeUps(const std::vector<int>& woken);
    void refreshSleepLists();
    void addRestLoads(bool add);
    void growSleepState();
    void halfKickAndDrift();
    void halfKick();
    // The half kick (and drift) of the listed grains, or of grains 0 .. count-1.
    template <bool Listed, bool Drift> void integrate(const int* grains, std::size_t count);
    void checkTimeStep() const;
    template <class Law> Energy energyWith(const Law& law) const;
    void checkFinite() const;
};

} // namespace dem
