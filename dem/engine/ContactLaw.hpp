#pragma once
// The Pournin viscoelastic-frictional contact law as a pure evaluator (HOOMD style): it knows
// the physics of one contact and nothing of particles, lists or threads.
#include <algorithm>
#include <cmath>
#include <limits>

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

// Component-wise choice; written as selects so that a loop calling the law vectorises.
constexpr Vec3 select(bool which, const Vec3& a, const Vec3& b) {
  return {which ? a.x : b.x, which ? a.y : b.y, which ? a.z : b.z};
}

class ContactLaw {
 public:
  ContactLaw(const PairParameters& p, bool clip_normal, double dt)
      : p_(p), fn_floor_(clip_normal ? 0.0 : -std::numeric_limits<double>::infinity()), dt_(dt) {}

  const PairParameters& parameters() const { return p_; }

  // spring: the tangential spring ξ_t of this contact, carried between steps and updated here.
  // Branch-free (each choice a select of values computed either way), so that the pair loop
  // can evaluate several contacts per SIMD instruction; the results are those of the branches.
  ContactForce evaluate(const ContactKinematics& c, Vec3& spring) const {
    const double vn = dot(c.v_rel, c.n);  // > 0 when separating; dξ_n/dt = -vn
    // The normal force never pulls when clipped (the floor is 0, otherwise -inf).
    const double fn = std::max(p_.kn * c.overlap - p_.cn * vn, fn_floor_);
    const Vec3 vt = c.v_rel - vn * c.n;

    // Rotate the spring into the current contact plane, keeping its length (the contact plane
    // turns with the pair), then stretch it by this step's tangential slip.
    Vec3 s = spring;
    const double len2 = dot(s, s);
    s -= dot(s, c.n) * c.n;
    const double new2 = dot(s, s);
    s *= new2 > 0 ? std::sqrt(len2 / (new2 > 0 ? new2 : 1.0)) : 1.0;
    s += dt_ * vt;

    Vec3 ft = -(p_.kt * s + p_.ct * vt);
    const double ft2 = dot(ft, ft);
    const double fmax = p_.mu * std::max(fn, 0.0);
    // Sliding: truncate the force to the Coulomb cone and the spring to match (Cundall–Strack).
    const bool slides = ft2 > fmax * fmax;
    ft *= slides ? fmax / std::sqrt(slides ? ft2 : 1.0) : 1.0;
    const Vec3 slid = (p_.kt > 0 ? -(1.0 / p_.kt) : 0.0) * (ft + p_.ct * vt);
    spring = select(slides, slid, s);
    return {fn * c.n + ft, ft};
  }

 private:
  PairParameters p_;
  double fn_floor_;
  double dt_;
};

}  // namespace rheodrum
