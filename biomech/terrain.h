// The ground the foot walks over, as a 2-D height profile (the model is
// sagittal): level, a ramp, stairs, or level ground with an obstacle. The foot's
// heel and toe are spheres on the shank; their contact with the profile is a
// Hunt-Crossley force (Hertz normal force with dissipation, smooth Coulomb
// friction), the law of Simbody's HuntCrossleyForce, applied by a force element
// because Simbody's point-contact trackers know half-spaces but not steps.
#pragma once

#include <Simbody.h>

#include <string>
#include <vector>

namespace mrknee::biomech {

// terrain.type and terrain.stair_direction; their words are terrainTypeWords()
// and stairDirectionWords() (scenario.h).
enum class TerrainType { Level, Ramp, Stairs, Obstacle };
enum class Stairs { Up, Down };  // which way the stairs go (grf_data.h indexes its data by StairDirection)

struct TerrainParams {
  TerrainType type = TerrainType::Level;
  double incline_rad = 0.0;    // ramp
  double stair_rise_m = 0.17, stair_run_m = 0.28;  // a common building-code step (17 cm by 28 cm)
  int stair_count = 4;
  Stairs stair_direction = Stairs::Up;  // down: each step lower by the rise
  double feature_x_m = 1.0;    // where the stairs or the obstacle begin along the path
  double obstacle_height_m = 0.05, obstacle_length_m = 0.10;
};

// The profile as a polyline of (x, y) vertices with level ground beyond its ends.
class TerrainProfile {
 public:
  explicit TerrainProfile(const TerrainParams& p);
  double height(double x) const;
  // The nearest point of the profile to c, and whether c is below the surface.
  struct Nearest {
    SimTK::Vec2 point;
    double distance;
    bool inside;
  };
  Nearest nearest(const SimTK::Vec2& c) const;
  double meanSlope() const { return slope_; }
  // The slope dy/dx under a foot at x: the height's central difference over 2 cm
  // (a foot's contact patch), so a step's edge reads as a steep ramp, not a jump.
  double slopeUnder(double x) const;
  static double stairSign(const TerrainParams& p) { return p.stair_direction == Stairs::Down ? -1.0 : 1.0; }
  const std::vector<SimTK::Vec2>& vertices() const { return v_; }

 private:
  std::vector<SimTK::Vec2> v_;
  double slope_ = 0.0;
};

struct ContactParams {
  // Hertz stiffness f = k delta^1.5, k = (4/3) sqrt(r) E_eff: for the 20 mm
  // spheres E_eff is about 1e7 Pa, a rubber sole (Walk.FootContactIsSimbodysHuntCrossleyLaw).
  double stiffness_n_per_m15 = 2e6;
  double dissipation_s_per_m = 1.0;  // Hunt-Crossley c: f = k delta^1.5 (1 + 1.5 c delta')
  double friction = 0.8;             // Coulomb coefficient, rubber sole on floor
  double transition_m_s = 0.05;      // smooth Coulomb: mu f_n tanh(v / v_t)
  // Friction law: "bristle" holds a loaded foot still (stiction), "smooth-coulomb"
  // creeps at the speed where mu f_n tanh(v / v_t) balances the load.
  std::string friction_model = "bristle";
  // Bristle (LuGre-type, Canudas de Wit et al. 1995, IEEE TAC 40:419, without the
  // Stribeck term): a tangential deflection z per sphere, z' = v - |v| z / z_s with
  // z_s = mu f_n / k_t, force -(k_t z + c_t z') within the Coulomb cone. k_t puts
  // 1 mm of elastic deflection under 0.25 body weights of braking; c_t damps the
  // loaded foot (about critical with a few kg).
  double bristle_stiffness_n_per_m = 2e5;
  double bristle_damping_ns_per_m = 1.5e3;
  double bristle_min_m = 5e-4;  // z_s floor: keeps z' bounded in a light contact (touch-down)
};

struct ContactSphere {
  SimTK::Vec3 station;  // in the shank frame
  double radius_m;
  std::string name;
};

// Contact of the foot's spheres with the terrain.
class FootContactElement : public SimTK::Force::Custom::Implementation {
 public:
  FootContactElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shank,
                     std::vector<ContactSphere> spheres, const TerrainProfile& terrain, const ContactParams& p)
      : forces_(forces), shank_(shank), spheres_(std::move(spheres)), terrain_(terrain), p_(p) {}
  struct Reading {
    double normal_force_n, gap_m;  // gap: distance of the sphere's surface above the ground (< 0: penetrating)
    SimTK::Vec2 point;             // the nearest ground point
    SimTK::Vec3 force;             // on the foot, in ground (normal and friction)
    SimTK::Vec3 contact_point;     // where it acts: the sphere's point nearest the ground
    SimTK::Vec3 normal;            // out of the ground
  };
  Reading read(const SimTK::State& s, int sphere) const;
  // Power of the contact forces on the foot (W), and the elastic energy of the
  // Hertz law, (2/5) k depth^2.5 per sphere (J).
  double power(const SimTK::State& s) const;
  double elasticEnergy(const SimTK::State& s) const;
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;
  int sphereCount() const { return static_cast<int>(spheres_.size()); }
  const ContactSphere& sphere(int i) const { return spheres_[i]; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  struct Contact {
    Reading r;
    SimTK::Vec3 normal;     // out of the ground
    SimTK::Vec3 velocity;   // of the contact point
    double bristle_rate;    // z' of the bristle law
  };
  // calcForce, realizeAcceleration, the work ledger's power and the recorder ask
  // for one state's contacts up to four times: contact() keeps those of the last
  // (t, y) asked about. A memo of a pure function of (t, y): no result changes.
  Contact contact(const SimTK::State& s, int i) const;
  Contact computeContact(const SimTK::State& s, int i) const;
  mutable double memo_t_ = NAN;
  mutable std::vector<double> memo_y_;
  mutable std::vector<Contact> memo_;
  mutable std::vector<char> memo_valid_;
  bool bristle() const { return p_.friction_model == "bristle"; }

  const SimTK::GeneralForceSubsystem& forces_;
  mutable SimTK::ZIndex bristle_z_;  // one deflection per sphere (bristle friction only)
  SimTK::MobilizedBody shank_;
  std::vector<ContactSphere> spheres_;
  const TerrainProfile& terrain_;
  ContactParams p_;
};

}  // namespace mrknee::biomech
