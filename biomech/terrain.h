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

struct TerrainParams {
  std::string type = "level";  // level | ramp | stairs | obstacle
  double incline_rad = 0.0;    // ramp
  double stair_rise_m = 0.17, stair_run_m = 0.28;  // a common building-code step (17 cm by 28 cm)
  int stair_count = 4;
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
};

struct ContactSphere {
  SimTK::Vec3 station;  // in the shank frame
  double radius_m;
  std::string name;
};

// Contact of the foot's spheres with the terrain.
class FootContactElement : public SimTK::Force::Custom::Implementation {
 public:
  FootContactElement(const SimTK::MobilizedBody& shank, std::vector<ContactSphere> spheres, const TerrainProfile& terrain,
                     const ContactParams& p)
      : shank_(shank), spheres_(std::move(spheres)), terrain_(terrain), p_(p) {}
  struct Reading {
    double normal_force_n, gap_m;  // gap: distance of the sphere's surface above the ground (< 0: penetrating)
    SimTK::Vec2 point;             // the nearest ground point
  };
  Reading read(const SimTK::State& s, int sphere) const;
  int sphereCount() const { return static_cast<int>(spheres_.size()); }
  const ContactSphere& sphere(int i) const { return spheres_[i]; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  struct Contact {
    Reading r;
    SimTK::Vec3 force;   // on the sphere, in ground
    SimTK::Vec3 normal;  // out of the ground
  };
  Contact contact(const SimTK::State& s, int i) const;

  SimTK::MobilizedBody shank_;
  std::vector<ContactSphere> spheres_;
  const TerrainProfile& terrain_;
  ContactParams p_;
};

}  // namespace mrknee::biomech
