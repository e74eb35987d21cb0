#include "Drift.hpp"

#include "NeighbourList.hpp"
#include "Simd.hpp"
#include "VelocityVerlet.hpp"

namespace rheodrum {

namespace {

// Counts, not a largest displacement or a flag: integer sums vectorise, a max of doubles does not.
// With Pending, the previous step's second half kick first, from the forces as the gather would
// have stored them (the same operations in the same order: the same bits as two passes).
template <bool Pending>
__attribute__((always_inline)) inline DriftCounts drift_loop(ParticleData& pd, const VecArray& ref,
                                                             const DriftInput& in, std::size_t begin,
                                                             std::size_t end) {
  double *x = pd.position.x.data(), *y = pd.position.y.data(), *z = pd.position.z.data();
  double *vx = pd.velocity.x.data(), *vy = pd.velocity.y.data(), *vz = pd.velocity.z.data();
  double *wx = pd.angular_velocity.x.data(), *wy = pd.angular_velocity.y.data(), *wz = pd.angular_velocity.z.data();
  const double *fx = pd.force.x.data(), *fy = pd.force.y.data(), *fz = pd.force.z.data();
  const double *tx = pd.torque.x.data(), *ty = pd.torque.y.data(), *tz = pd.torque.z.data();
  const Vec3 *pf = in.pending_force, *pt = in.pending_torque;
  const Vec3 g = in.weight;
  const double *rx = ref.x.data(), *ry = ref.y.data(), *rz = ref.z.data();
  const double dt = in.dt, hm = in.half_dt_m, hI = in.half_dt_I, lz = in.length_z, limit2 = in.half_skin2;
  std::int64_t beyond = 0, bad = 0;
#pragma GCC ivdep
  for (std::size_t i = begin; i < end; ++i) {
    using velocity_verlet::kick;
    double ux, uy, uz, ox, oy, oz;
    if constexpr (Pending) {  // the last step's second half kick (stage 4), then this one's first
      const double gx = g.x + pf[i].x, gy = g.y + pf[i].y, gz = g.z + pf[i].z;
      const double sx = pt[i].x, sy = pt[i].y, sz = pt[i].z;
      ux = kick(kick(vx[i], hm, gx), hm, gx), uy = kick(kick(vy[i], hm, gy), hm, gy), uz = kick(kick(vz[i], hm, gz), hm, gz);
      ox = kick(kick(wx[i], hI, sx), hI, sx), oy = kick(kick(wy[i], hI, sy), hI, sy), oz = kick(kick(wz[i], hI, sz), hI, sz);
    } else {
      ux = kick(vx[i], hm, fx[i]), uy = kick(vy[i], hm, fy[i]), uz = kick(vz[i], hm, fz[i]);
      ox = kick(wx[i], hI, tx[i]), oy = kick(wy[i], hI, ty[i]), oz = kick(wz[i], hI, tz[i]);
    }
    vx[i] = ux;
    vy[i] = uy;
    vz[i] = uz;
    wx[i] = ox;
    wy[i] = oy;
    wz[i] = oz;
    const double px = velocity_verlet::drift(x[i], dt, ux), py = velocity_verlet::drift(y[i], dt, uy);
    const double pz = velocity_verlet::wrap_axial(velocity_verlet::drift(z[i], dt, uz), lz);
    x[i] = px;
    y[i] = py;
    z[i] = pz;
    const double dx = px - rx[i], dy = py - ry[i], dz = NeighbourList::min_image(pz - rz[i], lz);
    const double d2 = dx * dx + dy * dy + dz * dz;
    beyond += d2 > limit2;
    const double s = d2 + ux + uy + uz + ox + oy + oz;
    bad += !(s - s == 0.0);  // inf - inf and NaN - NaN are NaN
  }
  return {beyond, bad};
}

RHEODRUM_SIMD DriftCounts drift_simd(ParticleData& pd, const VecArray& ref, const DriftInput& in, std::size_t begin,
                                     std::size_t end) {
  return in.pending_force ? drift_loop<true>(pd, ref, in, begin, end) : drift_loop<false>(pd, ref, in, begin, end);
}

DriftCounts drift_portable(ParticleData& pd, const VecArray& ref, const DriftInput& in, std::size_t begin,
                           std::size_t end) {
  return in.pending_force ? drift_loop<true>(pd, ref, in, begin, end) : drift_loop<false>(pd, ref, in, begin, end);
}

}  // namespace

DriftCounts kick_and_drift(ParticleData& pd, const VecArray& reference, const DriftInput& in, std::size_t begin,
                           std::size_t end) {
  return cpu_has_simd() ? drift_simd(pd, reference, in, begin, end) : drift_portable(pd, reference, in, begin, end);
}

}  // namespace rheodrum
