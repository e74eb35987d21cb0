#pragma once
// The drum: an exact rigid cylinder of radius R about the z axis, rotating at Ω, infinitely
// massive. Beads live inside it. This evaluator gives the contact geometry of one bead.
#include "ContactLaw.hpp"

namespace rheodrum {

struct WallContact {
  ContactKinematics kin;  // first body = bead, second = wall
  Vec3 contact_point;     // on the cylinder surface
};

class DrumWall {
 public:
  DrumWall(double radius, double omega) : R_(radius), omega_(omega) {}

  double radius() const { return R_; }
  double omega() const { return omega_; }
  void set_omega(double omega) { omega_ = omega; }

  // Wall velocity at a point: rigid rotation Ω e_z × r.
  Vec3 velocity_at(const Vec3& r) const { return {-omega_ * r.y, omega_ * r.x, 0.0}; }

  // Returns true and fills `out` when the bead overlaps the wall. The lever arm used for the
  // bead's contact-point velocity is its full radius, as in the bead–bead law.
  bool contact(const Vec3& x, const Vec3& v, const Vec3& w, double a, WallContact& out) const {
    const double r2 = x.x * x.x + x.y * x.y;
    const double reach = R_ - a;
    if (r2 <= reach * reach) return false;
    const double r = std::sqrt(r2);
    if (r == 0) return false;
    out.kin.n = Vec3{-x.x / r, -x.y / r, 0.0};
    out.kin.overlap = r + a - R_;
    out.contact_point = Vec3{x.x * R_ / r, x.y * R_ / r, x.z};
    out.kin.v_rel = v + cross(w, -a * out.kin.n) - velocity_at(out.contact_point);
    return true;
  }

 private:
  double R_;
  double omega_;
};

}  // namespace rheodrum
