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
  std::function<double(double)> mu, wellposedness;  // μ(I) and C(I)
};

// Throws naming the law and the missing entry.
RuntimeLaw make_law(const std::string& law, const Coefficients& c);

}  // namespace rheodrum
