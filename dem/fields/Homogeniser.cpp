#include "Homogeniser.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "FieldErrors.hpp"
#include "PrincipalAxes.hpp"

namespace rheodrum {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string describe(const DrumGeometry& g) {
  return "d = " + std::to_string(g.bead_diameter) + " m, rho_p = " + std::to_string(g.bead_density) +
         " kg/m3, R = " + std::to_string(g.drum_radius) + " m, L_z = " + std::to_string(g.length_z) + " m";
}
}  // namespace

void PrimaryFields::resize(std::size_t n) {
  count.assign(n, 0);
  rho.assign(n, 0);
  v.assign(3 * n, 0);
  sigma_k.assign(9 * n, 0);
  sigma_c.assign(9 * n, 0);
  L.assign(9 * n, 0);
}

void PrimaryFields::add_scaled(const PrimaryFields& o, double w) {
  const auto acc = [w](std::vector<double>& a, const std::vector<double>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) a[k] += w * b[k];
  };
  acc(count, o.count);
  acc(rho, o.rho);
  acc(v, o.v);
  acc(sigma_k, o.sigma_k);
  acc(sigma_c, o.sigma_c);
  acc(L, o.L);
}

BinAccumulator::BinAccumulator(const DrumGeometry& g, const HomogeniserOptions& o)
    : g_(g), o_(o), bins_(o.bin_size * g.bead_diameter, g.drum_radius, g.length_z), kernel_(o.kernel, bins_),
      sums_(bins_.size()) {}

void BinAccumulator::add(const SnapshotData& s) {
  if (!(DrumGeometry::of(s) == g_))
    throw std::invalid_argument(s.path + ": belongs to another drum (" + describe(DrumGeometry::of(s)) +
                                ") than the first snapshot (" + describe(g_) + "); homogenise each drum separately");
  const double m = g_.bead_density * std::numbers::pi / 6.0 * std::pow(g_.bead_diameter, 3);
  const std::size_t n = s.particles();
  const std::vector<std::int64_t> rows = rows_by_id(s);

  for (std::size_t i = 0; i < n; ++i) {
    const double* x = &s.position[3 * i];
    const double* v = &s.velocity[3 * i];
    kernel_.point(x[0], x[1], [&](std::size_t b, double w) {
      Sums& S = sums_[b];
      S.m += m * w;
      for (int a = 0; a < 3; ++a) {
        S.mv[a] += m * w * v[a];
        for (int c = 0; c < 3; ++c) S.mvv[3 * a + c] += m * w * v[a] * v[c];
      }
    });
    const long b = bins_.bin_of(x[0], x[1]);
    if (b < 0) continue;
    Sums& S = sums_[static_cast<std::size_t>(b)];
    const double xh[2] = {x[0] - bins_.centre(static_cast<std::size_t>(b) % bins_.nx()),
                          x[1] - bins_.centre(static_cast<std::size_t>(b) / bins_.nx())};
    S.n += 1;
    for (int a = 0; a < 2; ++a) {
      S.x[a] += xh[a];
      for (int c = 0; c < 2; ++c) S.xx[2 * a + c] += xh[a] * xh[c];
    }
    for (int a = 0; a < 3; ++a) {
      S.v[a] += v[a];
      for (int c = 0; c < 2; ++c) S.vx[2 * a + c] += v[a] * xh[c];
    }
  }

  // Contacts: −f ⊗ b spread along the branch, from the bead centre towards its partner (or
  // to the contact point on the wall); the branch already is the nearest periodic image.
  const std::size_t nc = s.contacts();
  for (std::size_t k = 0; k < nc; ++k) {
    const double* x = &s.position[3 * contact_bead_row(s, rows, k)];
    const double* f = &s.force[3 * k];
    const double* br = &s.branch[3 * k];
    kernel_.segment(x[0], x[1], x[0] - br[0], x[1] - br[1], [&](std::size_t b, double w) {
      double* sc = sums_[b].sc;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) sc[3 * a + c] -= f[a] * br[c] * w;
    });
  }
  ++snapshots_;
  contacts_ += static_cast<std::int64_t>(nc);
}

void BinAccumulator::merge(const BinAccumulator& o) {
  if (!(o.g_ == g_) || o.sums_.size() != sums_.size()) throw std::invalid_argument("BinAccumulator::merge: another drum or grid");
  static_assert(sizeof(Sums) % sizeof(double) == 0);
  for (std::size_t b = 0; b < sums_.size(); ++b) {
    auto* a = reinterpret_cast<double*>(&sums_[b]);
    const auto* c = reinterpret_cast<const double*>(&o.sums_[b]);
    for (std::size_t k = 0; k < sizeof(Sums) / sizeof(double); ++k) a[k] += c[k];
  }
  snapshots_ += o.snapshots_;
  contacts_ += o.contacts_;
}

std::vector<char> BinAccumulator::serialise() const {
  std::vector<char> out(2 * sizeof(std::int64_t) + sums_.size() * sizeof(Sums));
  std::memcpy(out.data(), &snapshots_, sizeof snapshots_);
  std::memcpy(out.data() + sizeof snapshots_, &contacts_, sizeof contacts_);
  std::memcpy(out.data() + 2 * sizeof(std::int64_t), sums_.data(), sums_.size() * sizeof(Sums));
  return out;
}

void BinAccumulator::restore(const std::vector<char>& in) {
  if (in.size() != 2 * sizeof(std::int64_t) + sums_.size() * sizeof(Sums))
    throw std::invalid_argument("the checkpoint's homogeniser state does not match the case's bins");
  std::memcpy(&snapshots_, in.data(), sizeof snapshots_);
  std::memcpy(&contacts_, in.data() + sizeof snapshots_, sizeof contacts_);
  std::memcpy(sums_.data(), in.data() + 2 * sizeof(std::int64_t), sums_.size() * sizeof(Sums));
}

PrimaryFields BinAccumulator::primaries() const {
  PrimaryFields p;
  const std::size_t nb = bins_.size();
  p.resize(nb);
  const double S = static_cast<double>(snapshots_);
  for (std::size_t b = 0; b < nb; ++b) {
    const Sums& s = sums_[b];
    p.count[b] = s.n / S;
    p.rho[b] = s.m / S;
    double v[3] = {nan, nan, nan};
    if (s.m > 0)
      for (int a = 0; a < 3; ++a) v[a] = s.mv[a] / s.m;
    for (int a = 0; a < 3; ++a) {
      p.v[3 * b + a] = v[a];
      for (int c = 0; c < 3; ++c) {
        p.sigma_k[9 * b + 3 * a + c] = s.m > 0 ? -(s.mvv[3 * a + c] - s.m * v[a] * v[c]) / S : 0.0;
        p.sigma_c[9 * b + 3 * a + c] = s.sc[3 * a + c] / S;
      }
    }
    // Regression about the bins' mean position and velocity; no gradient along the periodic z.
    double* L = &p.L[9 * b];
    if (s.n < 3) {
      for (int k = 0; k < 9; ++k) L[k] = nan;
      continue;
    }
    const double x0[2] = {s.x[0] / s.n, s.x[1] / s.n};
    const double v0[3] = {s.v[0] / s.n, s.v[1] / s.n, s.v[2] / s.n};
    Eigen::Matrix2d cxx;
    Eigen::Matrix<double, 3, 2> cvx;
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c) cxx(a, c) = s.xx[2 * a + c] - s.n * x0[a] * x0[c];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 2; ++c) cvx(a, c) = s.vx[2 * a + c] - s.n * v0[a] * x0[c];
    Eigen::Matrix<double, 3, 2> g;
    if (o_.regression == Regression::PerComponent) {
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) g(a, c) = cvx(a, c) / cxx(c, c);
    } else {
      g = cvx * cxx.inverse();
    }
    for (int a = 0; a < 3; ++a) {
      const bool zero = a == 2 && o_.axial_gradient == AxialGradient::Zero;
      L[3 * a] = zero ? 0.0 : g(a, 0);
      L[3 * a + 1] = zero ? 0.0 : g(a, 1);
      L[3 * a + 2] = 0.0;
    }
  }
  return p;
}

namespace {
using Mat = Eigen::Matrix3d;
Mat tensor(const std::vector<double>& a, std::size_t b) {
  Mat m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a[9 * b + 3 * i + j];
  return m;
}
void put(Field& f, std::size_t b, const Mat& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.data[9 * b + 3 * i + j] = m(i, j);
}
// The derived fields of one run (docs/homogenisation.md), each declared once with its unit and
// meaning and filled with NaN where a bin gives none.
struct DerivedFields {
  Field *count, *rho, *phi, *vel, *Lf, *Df, *Ddev, *Dvol, *div, *sk, *sc, *sig, *pf, *tau, *gd;
  Field *If, *mu, *kc, *cr, *th, *thd, *xid, *dd, *ddd, *r1, *r2, *r1d, *r2d, *flags, *valid;
};

DerivedFields declare_fields(FieldSet& fs, std::size_t nb) {
  const auto make = [&](const std::string& name, int comps, const std::string& unit, const std::string& what) {
    Field& f = fs[name];
    f.data.assign(nb * static_cast<std::size_t>(comps), nan);
    f.components = comps;
    f.unit = unit;
    f.description = what;
    return &f;
  };
  DerivedFields f;
  f.count = make("count", 1, "1", "mean number of bead centres in the bin per snapshot");
  f.rho = make("rho", 1, "kg/m^3", "density, sum of m G");
  f.phi = make("phi", 1, "1", "packing fraction rho / rho_p");
  f.vel = make("v", 3, "m/s", "velocity, momentum / density");
  f.Lf = make("L", 9, "1/s", "velocity gradient L_ij = dv_i/dx_j by regression (row-major)");
  f.Df = make("D", 9, "1/s", "strain rate (L + L^T)/2");
  f.Ddev = make("D_dev", 9, "1/s", "deviatoric strain rate D - tr(D)/3 I");
  f.Dvol = make("D_vol", 9, "1/s", "volumetric strain rate tr(D)/3 I");
  f.div = make("div_v", 1, "1/s", "velocity divergence tr(L)");
  f.sk = make("sigma_k", 9, "Pa", "kinetic stress (tension positive)");
  f.sc = make("sigma_c", 9, "Pa", "contact stress (tension positive)");
  f.sig = make("sigma", 9, "Pa", "total stress sigma_k + sigma_c");
  f.pf = make("p", 1, "Pa", "pressure -tr(sigma)/3 (positive in compression)");
  f.tau = make("tau", 9, "Pa", "deviatoric stress sigma + p I");
  f.gd = make("gamma_dot", 1, "1/s", "shear rate sqrt(2)|D|");
  f.If = make("I", 1, "1", "inertial number sqrt(2)|D| d sqrt(rho_p / p)");
  f.mu = make("mu", 1, "1", "friction |tau|_J / p, |tau|_J = sqrt(tau_ij tau_ij / 2)");
  f.kc = make("kinetic_contact_ratio", 1, "1", "|sigma_k| / |sigma_c|");
  f.cr = make("compressibility_ratio", 1, "1", "|D_vol| / |D_dev|");
  f.th = make("theta", 1, "deg", "smallest angle between in-plane principal directions of tau and D");
  f.thd = make("theta_dev", 1, "deg", "as theta, with D_dev");
  f.xid = make("xi_delta", 1, "1", "|xi1 - xi2| / (|xi1| + |xi2|), in-plane principal values of tau");
  f.dd = make("delta_delta", 1, "1", "|delta1 - delta2| / (|delta1| + |delta2|), of D");
  f.ddd = make("delta_dev_delta", 1, "1", "as delta_delta, of D_dev");
  f.r1 = make("xi1_delta1", 1, "Pa s", "collinearity: largest in-plane principal values, tau over D");
  f.r2 = make("xi2_delta2", 1, "Pa s", "collinearity: smallest in-plane principal values, tau over D");
  f.r1d = make("xi1_delta1_dev", 1, "Pa s", "as xi1_delta1, with D_dev");
  f.r2d = make("xi2_delta2_dev", 1, "Pa s", "as xi2_delta2, with D_dev");
  f.flags = make("flags", 1, "1", "bitmask: 1 few beads, 2 edge of the bed or drum, 4 no positive pressure, "
                                 "8 principal directions undefined");
  f.valid = make("valid", 1, "1", "1 where flags has none of 1, 2, 4: use in fits and statistics");
  return f;
}

// Bin b's derived fields from its primary ones (SPEC §3) and its flags but the edge.
void derive_bin(const PrimaryFields& p, std::size_t b, const DerivedFields& f, const DrumGeometry& g,
                const HomogeniserOptions& o) {
  const double d = g.bead_diameter, rp = g.bead_density;
  f.count->data[b] = p.count[b];
  f.rho->data[b] = p.rho[b];
  f.phi->data[b] = p.rho[b] / rp;
  for (int a = 0; a < 3; ++a) f.vel->data[3 * b + a] = p.v[3 * b + a];
  const Mat L = tensor(p.L, b), Sk = tensor(p.sigma_k, b), Sc = tensor(p.sigma_c, b);
  const Mat D = 0.5 * (L + L.transpose());
  const Mat Dv = D.trace() / 3.0 * Mat::Identity();
  const Mat Dd = D - Dv;
  const Mat S = Sk + Sc;
  const double pressure = -S.trace() / 3.0;
  const Mat T = S + pressure * Mat::Identity();
  put(*f.Lf, b, L);
  put(*f.Df, b, D);
  put(*f.Ddev, b, Dd);
  put(*f.Dvol, b, Dv);
  put(*f.sk, b, Sk);
  put(*f.sc, b, Sc);
  put(*f.sig, b, S);
  put(*f.tau, b, T);
  f.div->data[b] = L.trace();
  f.pf->data[b] = pressure;
  const double shear = std::sqrt(2.0) * D.norm();
  f.gd->data[b] = shear;
  if (pressure > 0) {
    f.If->data[b] = shear * d * std::sqrt(rp / pressure);
    f.mu->data[b] = std::sqrt(0.5 * T.squaredNorm()) / pressure;
  }
  f.kc->data[b] = Sk.norm() / Sc.norm();
  f.cr->data[b] = Dv.norm() / Dd.norm();
  int flag = 0;
  if (!(p.count[b] >= o.min_beads)) flag |= FewBeads;
  if (!(pressure > 0)) flag |= NoPressure;
  if (L.allFinite() && T.allFinite()) {
    const Coaxiality c = coaxiality(T, D), cd = coaxiality(T, Dd);
    f.th->data[b] = c.theta_deg;
    f.thd->data[b] = cd.theta_deg;
    f.xid->data[b] = c.xi_delta;
    f.dd->data[b] = c.delta_delta;
    f.ddd->data[b] = cd.delta_delta;
    f.r1->data[b] = c.ratio1;
    f.r2->data[b] = c.ratio2;
    f.r1d->data[b] = cd.ratio1;
    f.r2d->data[b] = cd.ratio2;
    if (!c.defined) flag |= UndefinedDirections;
  } else {
    flag |= UndefinedDirections;
  }
  f.flags->data[b] = flag;
}

// Edge of the bed or of the drum: a bin reaching outside the drum, or next to a bin with too
// few beads (the free surface), gives spurious gradients.
void flag_edges(const Bins& bins, double R, Field& flags) {
  const std::size_t n = bins.nx();
  const double w = bins.width();
  for (std::size_t iy = 0; iy < n; ++iy)
    for (std::size_t ix = 0; ix < n; ++ix) {
      const std::size_t b = bins.index(ix, iy);
      const double fx = std::abs(bins.centre(ix)) + 0.5 * w, fy = std::abs(bins.centre(iy)) + 0.5 * w;
      bool edge = fx * fx + fy * fy > R * R;
      const long nbr[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
      for (const auto& o4 : nbr) {
        const long jx = static_cast<long>(ix) + o4[0], jy = static_cast<long>(iy) + o4[1];
        if (jx < 0 || jy < 0 || jx >= static_cast<long>(n) || jy >= static_cast<long>(n) ||
            static_cast<int>(flags.data[bins.index(static_cast<std::size_t>(jx), static_cast<std::size_t>(jy))]) & FewBeads)
          edge = true;
      }
      if (edge) flags.data[b] = static_cast<int>(flags.data[b]) | Edge;
    }
}

}  // namespace

FieldSet derive(const PrimaryFields& p, const Bins& bins, const DrumGeometry& g, const HomogeniserOptions& o) {
  const std::size_t nb = bins.size();
  FieldSet fs;
  const DerivedFields f = declare_fields(fs, nb);
  for (std::size_t b = 0; b < nb; ++b) derive_bin(p, b, f, g, o);
  flag_edges(bins, g.drum_radius, *f.flags);
  for (std::size_t b = 0; b < nb; ++b)
    f.valid->data[b] = (static_cast<int>(f.flags->data[b]) & (FewBeads | Edge | NoPressure)) ? 0.0 : 1.0;
  return fs;
}

HomogenisedRun homogenise(const std::vector<std::string>& files, const HomogeniserOptions& o,
                          const std::string& source) {
  if (files.empty()) throw std::invalid_argument(source + ": no snapshots to homogenise");
  if (!(o.bin_size > 0)) throw std::invalid_argument("--bin " + std::to_string(o.bin_size) + " must be > 0 (bead diameters)");
  const bool wall_measured = o.wall_sectors > 0;
  const SnapshotData first = read_snapshot(files.front(), true, wall_measured);
  HomogenisedRun r;
  r.geometry = DrumGeometry::of(first);
  r.rpm = first.rpm;
  r.omega = first.omega;
  r.case_text = first.case_text;
  r.source = source;
  const std::int64_t total = static_cast<std::int64_t>(files.size());
  const std::int64_t group = o.protocol == TimeProtocol::Groups ? o.group_size : total;
  if (group < 1 || total % group != 0)
    throw std::invalid_argument(source + ": " + std::to_string(total) + " snapshots do not split into groups of " +
                                std::to_string(group) + " (--group-size)");
  const std::int64_t groups = total / group;
  PrimaryFields mean;
  Bins bins(o.bin_size * r.geometry.bead_diameter, r.geometry.drum_radius, r.geometry.length_z);
  FieldErrorEstimator errors(r.geometry, o, total);
  WallAccumulator wall(r.geometry, {o.wall_sectors, wall_friction_of(r.case_text)});
  mean.resize(bins.size());
  for (std::int64_t k = 0; k < groups; ++k) {
    BinAccumulator acc(r.geometry, o);
    for (std::int64_t s = k * group; s < (k + 1) * group; ++s) {
      const SnapshotData snap = s == 0 ? first : read_snapshot(files[static_cast<std::size_t>(s)], true, wall_measured);
      if (snap.rpm != r.rpm)
        throw std::invalid_argument(snap.path + ": is at " + std::to_string(snap.rpm) + " rpm, the run's first snapshot at " +
                                    std::to_string(r.rpm) + " rpm; give each run directory separately");
      acc.add(snap);
      errors.add(snap);
      if (wall_measured) wall.add(snap);
      if (s == 0) r.first_snapshot_time = snap.time;
      if (snap.steady >= 0) r.steady_snapshots = std::max<std::int64_t>(r.steady_snapshots, 0) + snap.steady;
    }
    r.contacts += acc.contacts_processed();
    if (groups == 1) mean = acc.primaries();
    else mean.add_scaled(acc.primaries(), 1.0 / static_cast<double>(groups));
  }
  r.snapshots = total;
  r.groups = groups;
  r.fields = derive(mean, bins, r.geometry, o);
  r.errors = errors.finish(r.fields);
  if (wall_measured) r.wall = wall.finish(r.errors.block_length);
  return r;
}

}  // namespace rheodrum
