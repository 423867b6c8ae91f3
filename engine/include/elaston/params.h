// Everything a run needs besides the sample. Every field has a documented default; validate() rejects
// a bad value with a message naming it and its accepted range.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "elaston/contact_law.h"
#include "elaston/types.h"

namespace elaston {

/// Contact law: F = Kn delta - Gn v_n along the normal (unclamped, as in the letter and LAMMPS
/// gran/hooke), plus, when mu > 0, a tangential spring Kt xi with Coulomb limit mu |Fn|.
struct Material {
  double kn = 1e4;   ///< normal stiffness, (0, inf)
  double gn = 16.0;  ///< absolute normal dashpot (force per velocity), [0, inf); ignored when restitution > 0
  double restitution = 0;  ///< if in (0, 1]: derive gn for this sphere-sphere restitution (equal spheres)
  double density = 1.0;    ///< (0, inf)
  double mu = 0.0;         ///< Coulomb friction, [0, inf); 0 switches off rotation and contact history
  double ktOverKn = 2.0 / 7.0;  ///< tangential stiffness ratio, (0, inf); used only when mu > 0
  double gtOverGn = 0.0;        ///< tangential dashpot ratio, [0, inf); used only when mu > 0
  double wallKn = 0.0;          ///< sphere-wall stiffness; 0 means "same as kn"; [0, inf)
  /// The normal contact law, chosen once for a run; only Linear is implemented (Hertz is refused).
  /// Last, so that the fields before it keep their positions in aggregate initialisers.
  ContactLawKind law = ContactLawKind::Linear;
  void validate() const;
};

enum class WallMode {
  StressControlled,  ///< six free walls loaded by sigma_i * current face area (the letter's method)
  Fixed,             ///< six rigid walls that do not move
  None               ///< no walls (open space)
};

struct WallControl {
  WallMode mode = WallMode::StressControlled;
  /// Target principal stresses sigma_x, sigma_y, sigma_z (compression positive), [0, inf).
  std::array<double, 3> stress = {1.0, 1.0, 1.0};
  /// The applied stress goes linearly from its start value to the target over rampTime, then holds.
  double rampTime = 0.0;
  /// Wall mass = massFactor * (mass of a monolayer of mean spheres covering the initial face), (0, inf).
  double massFactor = 1.0;
  /// Wall's own viscous damping (force per velocity), [0, inf) ...
  double damping = 0.0;
  /// ... plus dampingRatio * 2 sqrt(M_wall kn), [0, inf): a ratio against the wall resting on one
  /// contact spring, so that it scales with the wall mass and the stiffness.
  double dampingRatio = 0.0;
  void setHydrostatic(double p) { stress = {p, p, p}; }
  void validate() const;
};

enum class Relaxation {
  Dashpot,  ///< contact dashpots only (the letter)
  Viscous,  ///< plus global viscous damping F -= c m v, c = 2 zeta omega0
  Local,    ///< plus Cundall local damping a_i *= 1 - lambda sign(F_i v_i)
  Fire,     ///< FIRE minimiser (Bitzek et al. 2006) on spheres and walls, velocity Verlet
  Fire2     ///< FIRE 2.0's rules (Guenole et al. 2020: delay, half step back on P <= 0) on velocity Verlet
};
const char* relaxationName(Relaxation r);

struct RelaxationParams {
  Relaxation method = Relaxation::Fire;
  double viscousZeta = 0.05;  ///< Viscous: damping ratio against omega0 = sqrt(kn / m_mean), [0, inf)
  double localLambda = 0.7;   ///< Local: Cundall's lambda, [0, 1)
  // FIRE (Bitzek et al. 2006)
  int fireNMin = 5;
  double fireFInc = 1.1, fireFDec = 0.5, fireAlpha0 = 0.1, fireFAlpha = 0.99;
  double fireDtMaxFactor = 3.0;  ///< dt_max = factor * dt0, [1, 10]
  // FIRE 2.0 (Guenole et al. 2020) on the velocity Verlet step of FIRE (their semi-implicit Euler was
  // built and dropped: its staggered velocities leave the energy books open by ~10%, see
  // docs/performance.md); f_inc, f_dec and f_alpha are the fire* values above. On P <= 0 dt *= f_dec
  // unless that goes below dt_min (and alpha = fire2Alpha0), except during the first fire2Delay steps
  // of the run; then spheres and walls step back by dt/2 along their velocities and stop. After
  // fire2Delay steps in a row with P > 0, dt grows to dt_max and alpha decays.
  int fire2Delay = 20;             ///< N_delay, [0, 1000]
  double fire2Alpha0 = 0.25;       ///< alpha_start, (0, 1)
  double fire2DtMaxFactor = 3;     ///< dt_max = factor * dt0, [1, 20]; the paper's 10 blows up here
  double fire2DtMinFactor = 0.02;  ///< dt_min = factor * dt0, (0, 1]
  /// Preloading (off when 0): if the target's p R / kn is below preloadLevel, relax() first assembles
  /// the packing at p R / kn = preloadLevel, then unloads in preloadStages geometric steps to the target,
  /// the intermediate stages relaxed to preloadTolerance only. A different protocol from the letter's
  /// (straight to the target): it is several times faster at low pressure, and its effect on the
  /// statistics is measured by the speed-against-error study, not assumed away. [0, 0.1]
  double preloadLevel = 0.0;
  int preloadStages = 3;           ///< [1, 20]
  double preloadTolerance = 1e-2;  ///< (0, 1]
  void validate() const;
};

/// A run is at static equilibrium when all three measures are below their tolerances and the applied
/// stress has reached its target.
struct Tolerances {
  double unbalancedForce = 1e-3;  ///< mean |net force| / mean |contact force|
  double kineticRatio = 1e-4;     ///< E_kin / E_elastic
  double wallStress = 1e-2;       ///< max_i |sigma_wall_i - target_i| / target_i (stress-controlled walls)
  int checkInterval = 50;         ///< steps between checks, [1, 1e6]
  std::int64_t maxSteps = 2'000'000;
  void validate() const;
};

struct IntegrationParams {
  /// dt = dtFactor sqrt(m_min / k_max) (sqrt(1 + zeta^2) - zeta) unless dt > 0 is given, zeta the
  /// dashpot's damping ratio for two of the lightest spheres. With the letter's Kn = 1e4, Gn = 16 and
  /// m = pi/6 (zeta = 0.156) this gives 9.3e-4 at 0.15 (the letter used 1e-3). Velocity Verlet is
  /// stable for omega_max dt < 2; a sphere with 12 contacts has omega_max^2 <~ 8 k / m: limit ~0.7
  /// (measured: FIRE blows up at 4.7 dt0 = 0.70), and at 0.7 the energy books are already off by 10%,
  /// hence the accepted range (0, 0.5]. FIRE grows dt to at most 0.5 of the scale whatever dtFactor is.
  /// The automatic step is also at most m_min / (8 g) (Simulation::dampingStepLimit), which caps FIRE's
  /// growth of dt as well: beyond it strong dashpots make the explicit step gain energy.
  double dtFactor = 0.15;  ///< (0, 0.5]
  double dt = 0.0;         ///< fixed time step if > 0
  /// Verlet skin in mean diameters, (0, 2]. With one lane a pure speed setting: any skin gives the same
  /// trajectory bit for bit (lanes > 1 balance their pairs over the list, so there it moves the sums).
  double skin = 0.1;
  /// Number of lanes the force loop is split into. The result depends on lanes (a fixed parameter of a
  /// run) and never on the number of threads that execute them.
  int lanes = 1;  ///< [1, 64]
  /// Spatially sort spheres by cell when the simulation is created (cache locality).
  bool sortSpheres = true;
  Vec3 gravity{0, 0, 0};
  /// Book the energy taken by each dissipation mechanism exactly (costs a second force array in the
  /// frictionless hot loop). Off: the dashpot share is not booked and the energy check of a blow-up
  /// is skipped; the trajectory is the same bit for bit.
  bool exactEnergyBooks = true;
  /// Keep a restore point every this many steps (blow-ups roll back to it), [1, inf).
  std::int64_t checkpointInterval = 5000;
  void validate() const;
};

struct SimulationConfig {
  Material material;
  WallControl walls;
  RelaxationParams relaxation;
  Tolerances tolerances;
  IntegrationParams integration;
  void validate() const;
};

}  // namespace elaston
