#pragma once
// The Pournin viscoelastic-frictional contact law as a pure evaluator (HOOMD style): it knows
// the physics of one contact and nothing of particles, lists or threads.
#include <algorithm>

#include "PairParameters.hpp"
#include "Vec3.hpp"

namespace rheodrum {

// What the caller measures of one contact. n points from the second body to the first (the
// direction of the normal force on the first); v_rel is the velocity of the first body's
// contact point relative to the second's.
struct ContactKinematics {
  Vec3 n;
  double overlap = 0;  // ξ_n > 0 in contact
  Vec3 v_rel;
};

struct ContactForce {
  Vec3 force;       // on the first body
  Vec3 tangential;  // tangential part of force (for torques)
};

class ContactLaw {
 public:
  ContactLaw(const PairParameters& p, bool clip_normal, double dt)
      : p_(p), clip_(clip_normal), dt_(dt) {}

  const PairParameters& parameters() const { return p_; }

  // spring: the tangential spring ξ_t of this contact, carried between steps and updated here.
  ContactForce evaluate(const ContactKinematics& c, Vec3& spring) const {
    const double vn = dot(c.v_rel, c.n);  // > 0 when separating; dξ_n/dt = -vn
    double fn = p_.kn * c.overlap - p_.cn * vn;
    if (clip_ && fn < 0) fn = 0;  // the normal force never pulls
    const Vec3 vt = c.v_rel - vn * c.n;

    // Rotate the spring into the current contact plane, keeping its length (the contact plane
    // turns with the pair), then stretch it by this step's tangential slip.
    Vec3 s = spring;
    const double len2 = dot(s, s);
    s -= dot(s, c.n) * c.n;
    const double new2 = dot(s, s);
    if (new2 > 0) s *= std::sqrt(len2 / new2);
    s += dt_ * vt;

    Vec3 ft = -(p_.kt * s + p_.ct * vt);
    const double ft2 = dot(ft, ft);
    const double fmax = p_.mu * std::max(fn, 0.0);
    if (ft2 > fmax * fmax) {
      // Sliding: truncate the force to the Coulomb cone and the spring to match (Cundall–Strack).
      ft *= fmax / std::sqrt(ft2);
      s = p_.kt > 0 ? -(1.0 / p_.kt) * (ft + p_.ct * vt) : Vec3{};
    }
    spring = s;
    return {fn * c.n + ft, ft};
  }

 private:
  PairParameters p_;
  bool clip_;
  double dt_;
};

}  // namespace rheodrum
