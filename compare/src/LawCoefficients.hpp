#pragma once
// The friction laws by their OpenFOAM model names (JopMuI, daCruzMuI, logLinearMuI, BarkerGrayMuI)
// and coefficient entries, as run-time objects over the one μ(I) header (continuum/muI).
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rheodrum {

using Coefficients = std::map<std::string, double>;

// The coefficient entries of a law's <Law>Coeffs dictionary, in order; empty for an unknown law.
const std::vector<std::string>& coefficient_names(const std::string& law);

struct RuntimeLaw {
  std::string name;
  std::function<double(double)> mu, nu, wellposedness;  // μ(I), ν(I) = I μ'/μ and C(I)
  // The non-local fluidity (A > 0): its short waves are bounded at every I (docs/stability.md),
  // so C(I), here its local limit's, does not make it ill-posed.
  bool bounded_short_waves = false;
};

// The law's coefficient values in its order; throws naming the law and the missing entry.
std::vector<double> coefficient_values(const std::string& law, const Coefficients& c);

// Throws naming the law and the missing entry.
RuntimeLaw make_law(const std::string& law, const Coefficients& c);

// The <Law>Coeffs blocks of an OpenFOAM coefficient file (a case's constant/muICoefficients,
// `compare fit`'s muIFits, cases/common/continuum/constant/muILiterature).
std::map<std::string, Coefficients> read_coefficient_file(const std::string& path);

}  // namespace rheodrum
